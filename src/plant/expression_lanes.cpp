// ExpressionLanes (expression_lanes.hpp): muParser 2.3.3's bytecode run over lanes. Every case
// below is ParserBase::ParseCmdCodeBulk's for the same opcode, over m lanes (compiled without
// -ffast-math and, in ISO C++ mode, without contraction: each operation rounds as muParser's).
#include "expression_lanes.hpp"

#include <muParser.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace mrm::detail {

namespace {

// Whether two tokens are the same opcode with the same callback, argument count and jump (the
// variables and constants may differ: they are per lane).
bool same_shape(const mu::SToken& a, const mu::SToken& b) noexcept {
  if (a.Cmd != b.Cmd) return false;
  switch (a.Cmd) {
    case mu::cmFUNC:
    case mu::cmFUNC_STR:
    case mu::cmFUNC_BULK:
      return a.Fun.cb == b.Fun.cb && a.Fun.argc == b.Fun.argc && a.Fun.idx == b.Fun.idx;
    case mu::cmIF:
    case mu::cmELSE:
    case mu::cmENDIF:
      return a.Oprt.offset == b.Oprt.offset;
    default:
      return true;
  }
}

// The bytecode of `e`, its cmEND excluded.
std::vector<mu::SToken> tokens_of(const Expression& e) {
  const mu::ParserByteCode& code = expression_parser(e).GetByteCode();
  std::vector<mu::SToken> t;
  const mu::SToken* base = code.GetBase();
  for (std::size_t k = 0; k < code.GetSize() && base[k].Cmd != mu::cmEND; ++k) t.push_back(base[k]);
  return t;
}

bool same_shape(const std::vector<mu::SToken>& a, const std::vector<mu::SToken>& b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!same_shape(a[k], b[k])) return false;
  return true;
}

constexpr int kMaxVariadicArgs = 64;

// The opcodes this file runs lanes wide; the stack depth the bytecode needs (a straight-line
// bound: both branches of a ternary counted), or -1 for a shape it does not run.
int wide_depth(const std::vector<mu::SToken>& t) noexcept {
  int sidx = 0, depth = 0;
  for (const mu::SToken& k : t) {
    switch (k.Cmd) {
      case mu::cmLE:
      case mu::cmGE:
      case mu::cmNEQ:
      case mu::cmEQ:
      case mu::cmLT:
      case mu::cmGT:
      case mu::cmADD:
      case mu::cmSUB:
      case mu::cmMUL:
      case mu::cmDIV:
      case mu::cmPOW:
      case mu::cmLAND:
      case mu::cmLOR:
      case mu::cmIF:
        --sidx;
        break;
      case mu::cmELSE:
      case mu::cmENDIF:
        break;
      case mu::cmVAR:
      case mu::cmVAL:
      case mu::cmVARPOW2:
      case mu::cmVARPOW3:
      case mu::cmVARPOW4:
      case mu::cmVARMUL:
        ++sidx;
        break;
      case mu::cmFUNC:
        if (k.Fun.argc >= 0 && k.Fun.argc <= 3)
          sidx -= k.Fun.argc - 1;
        else if (k.Fun.argc < 0 && -k.Fun.argc <= kMaxVariadicArgs)
          sidx -= -k.Fun.argc - 1;
        else
          return -1;
        break;
      default:
        return -1;  // string and bulk functions, assignment, anything else
    }
    if (sidx < 0) return -1;
    depth = std::max(depth, sidx);
  }
  return sidx >= 1 ? depth : -1;
}

}  // namespace

ExpressionLanes::ExpressionLanes(const std::vector<const Expression*>& lanes)
    : lanes_(static_cast<int>(lanes.size())), group_of_(lanes.size(), -1) {
  std::vector<std::vector<mu::SToken>> shape;  // per group: its first lane's tokens
  for (std::size_t l = 0; l < lanes.size(); ++l) {
    if (lanes[l] == nullptr) continue;
    std::vector<mu::SToken> t = tokens_of(*lanes[l]);
    std::size_t g = 0;
    while (g < shape.size() && !same_shape(shape[g], t)) ++g;
    if (g == shape.size()) {
      shape.push_back(t);
      groups_.emplace_back();
    }
    groups_[g].lane.push_back(static_cast<int>(l));
    groups_[g].expr.push_back(lanes[l]);
    group_of_[l] = static_cast<int>(g);
  }
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    Group& gr = groups_[g];
    const std::vector<mu::SToken>& t0 = shape[g];
    const int depth = wide_depth(t0);
    gr.wide = depth >= 1;
    if (!gr.wide) continue;
    // Pure callbacks: the functions muParser may fold (its built-ins and the math memo's; not rnd).
    const mu::funmap_type& funs = expression_parser(*gr.expr[0]).GetFunDef();
    const auto m = gr.lane.size();
    gr.depth = depth;
    gr.stack.assign(static_cast<std::size_t>(depth + 2) * m, 0.0);
    gr.args.assign(kMaxVariadicArgs, 0.0);
    gr.ptr.assign(t0.size() * m, nullptr);
    gr.data.assign(t0.size() * m, 0.0);
    gr.data2.assign(t0.size() * m, 0.0);
    for (std::size_t j = 0; j < m; ++j) {
      const std::vector<mu::SToken> t = tokens_of(*gr.expr[j]);
      for (std::size_t k = 0; k < t.size(); ++k) {
        switch (t[k].Cmd) {
          case mu::cmVAR:
          case mu::cmVAL:
          case mu::cmVARPOW2:
          case mu::cmVARPOW3:
          case mu::cmVARPOW4:
          case mu::cmVARMUL:
            gr.ptr[k * m + j] = t[k].Val.ptr;
            gr.data[k * m + j] = t[k].Val.data;
            gr.data2[k * m + j] = t[k].Val.data2;
            break;
          default:
            break;
        }
      }
    }
    for (std::size_t k = 0; k < t0.size(); ++k) {
      Op op;
      op.cmd = t0[k].Cmd;
      op.token = static_cast<int>(k);
      if (op.cmd == mu::cmFUNC) {
        op.argc = t0[k].Fun.argc;
        op.fun = t0[k].Fun.cb._pRawFun;
        op.user = t0[k].Fun.cb._pUserData;
        for (const auto& [name, cb] : funs)
          if (cb.GetAddr() == reinterpret_cast<void*>(op.fun) && cb.GetUserData() == op.user && cb.IsOptimizable())
            op.pure = true;
      } else if (op.cmd == mu::cmIF || op.cmd == mu::cmELSE) {
        op.offset = t0[k].Oprt.offset;
      }
      gr.ops.push_back(op);
    }
  }
  group_wanted_.assign(groups_.size(), 0);
}

int ExpressionLanes::wide_groups() const noexcept {
  return static_cast<int>(std::count_if(groups_.begin(), groups_.end(), [](const Group& g) { return g.wide; }));
}

namespace {
// muParser's callback call for argc arguments (SToken::Fun.cb.call_fun), rebuilt from the op.
mu::generic_callable_type callable(mu::erased_fun_type fun, void* user) noexcept {
  mu::generic_callable_type cb{};
  cb._pRawFun = fun;
  cb._pUserData = user;
  return cb;
}

bool same_bits(double a, double b) noexcept {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
}  // namespace

// The binary opcodes are written out one by one, in muParser's own form (`a[j] += b[j]`), on
// purpose: one helper taking the operation as a lambda (`a[j] = f(a[j], b[j])`) compiled to code
// that takes a NaN's sign from the other operand of an addition of two NaNs, and the fuzz test
// saw it (atanh(2) + log10(...)). The bits of NaN results hang on the compiler keeping the
// operand order of commutative operations, here as in muParser's build.
bool ExpressionLanes::eval_wide(const Group& g) const noexcept {
  const std::size_t m = g.lane.size();
  double* const S = g.stack.data();
  int sidx = 0;
  const auto at = [&](int depth) { return S + static_cast<std::size_t>(depth) * m; };
  const std::size_t n_ops = g.ops.size();
  for (std::size_t o = 0; o < n_ops; ++o) {
    const Op& op = g.ops[o];
    const std::size_t tk = static_cast<std::size_t>(op.token) * m;
    switch (op.cmd) {
      case mu::cmLE: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] = a[j] <= b[j];
        continue;
      }
      case mu::cmGE: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] = a[j] >= b[j];
        continue;
      }
      case mu::cmNEQ: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] = a[j] != b[j];
        continue;
      }
      case mu::cmEQ: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] = a[j] == b[j];
        continue;
      }
      case mu::cmLT: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] = a[j] < b[j];
        continue;
      }
      case mu::cmGT: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] = a[j] > b[j];
        continue;
      }
      case mu::cmADD: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] += b[j];
        continue;
      }
      case mu::cmSUB: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] -= b[j];
        continue;
      }
      case mu::cmMUL: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] *= b[j];
        continue;
      }
      case mu::cmDIV: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] /= b[j];
        continue;
      }
      case mu::cmPOW: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        // std::pow is pure: the previous lane's value at bitwise equal arguments (cos(t)^2 of
        // lanes that share t is one call).
        double last_x = 0.0, last_y = 0.0, last_v = 0.0;
        for (std::size_t j = 0; j < m; ++j) {
          const double x = a[j], y = b[j];
          if (j > 0 && same_bits(x, last_x) && same_bits(y, last_y)) {
            a[j] = last_v;
            continue;
          }
          last_x = x;
          last_y = y;
          last_v = mu::MathImpl<double>::Pow(x, y);
          a[j] = last_v;
        }
        continue;
      }
      case mu::cmLAND: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] = a[j] && b[j];
        continue;
      }
      case mu::cmLOR: {
        --sidx;
        double* a = at(sidx);
        const double* b = at(sidx + 1);
        for (std::size_t j = 0; j < m; ++j) a[j] = a[j] || b[j];
        continue;
      }
      case mu::cmIF: {
        // muParser: if (Stack[sidx--] == 0) jump. Lanes wide only while every lane goes one way.
        const double* c = at(sidx--);
        const bool jump = c[0] == 0;
        for (std::size_t j = 1; j < m; ++j)
          if ((c[j] == 0) != jump) return false;
        if (jump) o += static_cast<std::size_t>(op.offset);
        continue;
      }
      case mu::cmELSE:
        o += static_cast<std::size_t>(op.offset);
        continue;
      case mu::cmENDIF:
        continue;
      case mu::cmVAR: {
        double* a = at(++sidx);
        const double* const* p = g.ptr.data() + tk;
        for (std::size_t j = 0; j < m; ++j) a[j] = *p[j];
        continue;
      }
      case mu::cmVAL: {
        double* a = at(++sidx);
        const double* d2 = g.data2.data() + tk;
        for (std::size_t j = 0; j < m; ++j) a[j] = d2[j];
        continue;
      }
      case mu::cmVARPOW2: {
        double* a = at(++sidx);
        const double* const* p = g.ptr.data() + tk;
        for (std::size_t j = 0; j < m; ++j) {
          const double buf = *p[j];
          a[j] = buf * buf;
        }
        continue;
      }
      case mu::cmVARPOW3: {
        double* a = at(++sidx);
        const double* const* p = g.ptr.data() + tk;
        for (std::size_t j = 0; j < m; ++j) {
          const double buf = *p[j];
          a[j] = buf * buf * buf;
        }
        continue;
      }
      case mu::cmVARPOW4: {
        double* a = at(++sidx);
        const double* const* p = g.ptr.data() + tk;
        for (std::size_t j = 0; j < m; ++j) {
          const double buf = *p[j];
          a[j] = buf * buf * buf * buf;
        }
        continue;
      }
      case mu::cmVARMUL: {
        double* a = at(++sidx);
        const double* const* p = g.ptr.data() + tk;
        const double* d = g.data.data() + tk;
        const double* d2 = g.data2.data() + tk;
        for (std::size_t j = 0; j < m; ++j) a[j] = *p[j] * d[j] + d2[j];
        continue;
      }
      case mu::cmFUNC: {
        const mu::generic_callable_type cb = callable(op.fun, op.user);
        switch (op.argc) {
          case 0: {
            double* a = at(++sidx);
            for (std::size_t j = 0; j < m; ++j) a[j] = cb.call_fun<0>();
            continue;
          }
          case 1: {
            double* a = at(sidx);
            // A pure function of the previous lane's argument bits: its value (the lanes of a
            // batch share t, and sin(t) is then one call).
            double last_x = 0.0, last_y = 0.0;
            for (std::size_t j = 0; j < m; ++j) {
              const double x = a[j];
              if (op.pure && j > 0 && same_bits(x, last_x)) {
                a[j] = last_y;
                continue;
              }
              last_x = x;
              last_y = cb.call_fun<1>(x);
              a[j] = last_y;
            }
            continue;
          }
          case 2: {
            sidx -= 1;
            double* a = at(sidx);
            const double* b = at(sidx + 1);
            for (std::size_t j = 0; j < m; ++j) a[j] = cb.call_fun<2>(a[j], b[j]);
            continue;
          }
          case 3: {
            sidx -= 2;
            double* a = at(sidx);
            const double* b = at(sidx + 1);
            const double* c = at(sidx + 2);
            for (std::size_t j = 0; j < m; ++j) a[j] = cb.call_fun<3>(a[j], b[j], c[j]);
            continue;
          }
          default: {  // a variable count, stored negative: the arguments in stack order
            const int n = -op.argc;
            sidx -= n - 1;
            double* args = g.args.data();
            for (std::size_t j = 0; j < m; ++j) {
              for (int i = 0; i < n; ++i) args[i] = at(sidx + i)[j];
              at(sidx)[j] = cb.call_multfun(args, n);
            }
            continue;
          }
        }
      }
      default:
        return false;  // not reached: the shape was checked at construction
    }
  }
  return true;
}

void ExpressionLanes::eval(const unsigned char* want, double* out) const noexcept {
  std::fill(group_wanted_.begin(), group_wanted_.end(), 0);
  for (int l = 0; l < lanes_; ++l)
    if (want[l] && group_of_[static_cast<std::size_t>(l)] >= 0)
      group_wanted_[static_cast<std::size_t>(group_of_[static_cast<std::size_t>(l)])] = 1;
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    if (!group_wanted_[gi]) continue;
    const Group& g = groups_[gi];
    const std::size_t m = g.lane.size();
    if (g.wide && eval_wide(g)) {
      const double* r = g.stack.data() + m;  // the result: muParser's Stack[1]
      for (std::size_t j = 0; j < m; ++j) out[g.lane[j]] = r[j];
      if (mix_for_tests_ && m >= 2) std::swap(out[g.lane[0]], out[g.lane[1]]);
      continue;
    }
    for (std::size_t j = 0; j < m; ++j)
      if (want[g.lane[j]]) out[g.lane[j]] = g.expr[j]->eval();
  }
}

}  // namespace mrm::detail
