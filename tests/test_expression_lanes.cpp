// ExpressionLanes (src/plant/expression_lanes.hpp): muParser's bytecode run over lanes gives every
// lane bitwise what its own Expression::eval() gives, on expressions fuzzed from the grammar of the
// fault and disturbance files (muParser's functions and operators, parameters, the plant's
// variables) with random constants and variable values (0, -0, negatives, huge, tiny, inf, NaN);
// a lane mix-up is seen; eval allocates, locks, throws and prints nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "mrm/plant/expression.hpp"
#include "plant/expression_lanes.hpp"
#include "realtime_counter.hpp"

using namespace mrm;
namespace rt = mrm::test_support::rt;

namespace {

const SourceLocation kWhere{"test", 0, "expr"};
constexpr int kDof = 3;

// A random expression over the plant's variables and two parameters A, B.
class Grammar {
 public:
  explicit Grammar(std::uint64_t seed) : rng_(seed) {}

  std::string expr(int depth) {
    const int pick = depth <= 0 ? uniform(0, 2) : uniform(0, 12);
    switch (pick) {
      case 0:
        return variable();
      case 1:
        return constant();
      case 2:
        return uniform(0, 1) ? "A" : "B";
      case 3:
      case 4:
        return "(" + expr(depth - 1) + binary() + expr(depth - 1) + ")";
      case 5:
        return expr(depth - 1) + binary() + expr(depth - 1);
      case 6:
      case 7:
        return function1() + "(" + expr(depth - 1) + ")";
      case 8:
        return function_n() + "(" + expr(depth - 1) + "," + expr(depth - 1) + ")";
      case 9:
        return "-" + expr(depth - 1);
      case 10:
        return variable() + "^" + std::to_string(uniform(2, 4));  // muParser's cmVARPOW2..4
      case 11:
        return "(" + expr(depth - 1) + comparison() + expr(depth - 1) + " ? " + expr(depth - 1) + " : " +
               expr(depth - 1) + ")";
      default:
        return "(" + expr(depth - 1) + (uniform(0, 1) ? " && " : " || ") + expr(depth - 1) + ")";
    }
  }

  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::string variable() {
    static const char* names[] = {"t", "theta", "dtheta", "tau", "theta1", "theta2", "theta3", "dtheta1", "dtheta3"};
    return names[uniform(0, 8)];
  }
  std::string constant() {
    static const char* c[] = {"0", "1", "2", "0.5", "3.25", "1e-3", "1e300", "pi", "_e", "7"};
    return c[uniform(0, 9)];
  }
  std::string binary() {
    static const char* ops[] = {"+", "-", "*", "/", "^"};
    return ops[uniform(0, 4)];
  }
  std::string comparison() {
    static const char* ops[] = {"<", ">", "<=", ">=", "==", "!="};
    return ops[uniform(0, 5)];
  }
  std::string function1() {
    static const char* f[] = {"sin", "cos", "tan",   "asin", "acos", "atan", "sinh", "cosh", "tanh",  "exp",
                              "log", "ln",  "log10", "log2", "sqrt", "abs",  "sign", "rint", "asinh", "atanh"};
    return f[uniform(0, 19)];
  }
  std::string function_n() {
    static const char* f[] = {"min", "max", "sum", "avg"};
    return f[uniform(0, 3)];
  }
  std::mt19937_64 rng_;
};

double pick_value(Grammar& g) {
  static const double special[] = {0.0,
                                   -0.0,
                                   1.0,
                                   -1.0,
                                   1e300,
                                   -1e300,
                                   1e-310,
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::quiet_NaN(),
                                   0.5,
                                   2.0};
  if (g.uniform(0, 2) == 0) return special[g.uniform(0, 11)];
  return std::uniform_real_distribution<double>(-4.0, 4.0)(g.rng());
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Batch {
  std::vector<std::unique_ptr<Expression>> e;  // one per lane
  std::vector<const Expression*> ptr;
};

// K lanes of `text`, each with its own parameters A, B and its own variables.
Batch make_batch(const std::string& text, int lanes, Grammar& g, bool same_parameters) {
  Batch b;
  const double a0 = pick_value(g), b0 = pick_value(g);
  for (int l = 0; l < lanes; ++l) {
    const double A = same_parameters ? a0 : (g.uniform(0, 3) == 0 ? a0 : pick_value(g));
    const double B = same_parameters ? b0 : pick_value(g);
    b.e.push_back(std::make_unique<Expression>(text, plant_expression_variables(kDof), kWhere,
                                               std::vector<NamedConstant>{{"A", A}, {"B", B}}));
    b.ptr.push_back(b.e.back().get());
  }
  return b;
}

// Sets every lane's variables: lanes share t (as a lockstep batch does) or not, the rest random.
void set_variables(Batch& b, Grammar& g) {
  const double t = pick_value(g);
  const std::size_t slots = plant_expression_variables(kDof).size();
  for (auto& e : b.e) {
    e->set(0, g.uniform(0, 3) == 0 ? pick_value(g) : t);
    for (std::size_t s = 1; s < slots; ++s) e->set(static_cast<int>(s), g.uniform(0, 4) == 0 ? t : pick_value(g));
  }
}

struct FuzzResult {
  int expressions = 0, evaluations = 0, mismatches = 0, wide_groups = 0, groups = 0;
  std::string first_mismatch;
};

FuzzResult fuzz(std::uint64_t seed, int cases, bool mix) {
  Grammar g(seed);
  FuzzResult r;
  const int lanes_choice[] = {1, 2, 3, 8, 13};
  for (int c = 0; c < cases; ++c) {
    const std::string text = g.expr(g.uniform(1, 4));
    const int K = lanes_choice[g.uniform(0, 4)];
    Batch b;
    try {
      b = make_batch(text, K, g, g.uniform(0, 2) == 0);
    } catch (const std::exception&) {
      continue;  // a text muParser rejects (e.g. a constant folded into an error): not this test's
    }
    detail::ExpressionLanes lanes(b.ptr);
    lanes.mix_lanes_for_tests(mix);
    ++r.expressions;
    r.groups += lanes.groups();
    r.wide_groups += lanes.wide_groups();
    std::vector<unsigned char> want(static_cast<std::size_t>(K), 1);
    std::vector<double> out(static_cast<std::size_t>(K), 0.0);
    for (int round = 0; round < 6; ++round) {
      set_variables(b, g);
      for (int l = 0; l < K; ++l) want[static_cast<std::size_t>(l)] = round % 3 == 2 ? g.uniform(0, 1) : 1;
      std::fill(out.begin(), out.end(), -12345.0);
      lanes.eval(want.data(), out.data());
      for (int l = 0; l < K; ++l) {
        if (!want[static_cast<std::size_t>(l)]) continue;
        ++r.evaluations;
        const double expected = b.e[static_cast<std::size_t>(l)]->eval();
        if (!same_bits(out[static_cast<std::size_t>(l)], expected)) {
          if (r.mismatches++ == 0)
            r.first_mismatch = "\"" + text + "\" lane " + std::to_string(l) + " of " + std::to_string(K) + ": " +
                               std::to_string(out[static_cast<std::size_t>(l)]) + " vs " + std::to_string(expected);
        }
      }
    }
  }
  return r;
}

}  // namespace

TEST(ExpressionLanes, FuzzedExpressionsGiveEveryLaneItsOwnEvalBits) {
  const FuzzResult r = fuzz(20261225, 3000, false);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
  // Not vacuous: most expressions compiled, most groups ran lanes wide, many lanes compared.
  EXPECT_GT(r.expressions, 2500);
  EXPECT_GT(r.evaluations, 50000);
  EXPECT_GT(r.wide_groups, r.groups * 9 / 10) << r.wide_groups << " of " << r.groups;
}

TEST(ExpressionLanes, AMixUpOfTwoLanesIsSeen) {
  const FuzzResult r = fuzz(7, 400, true);
  EXPECT_GT(r.mismatches, 0);
}

TEST(ExpressionLanes, TheFixturesDisturbancesRunLanesWideInOneGroup) {
  Grammar g(1);
  for (const char* text : {"A*sin(t)", "A*sin(t) - B*cos(t)^2", "A*sin(t)^2 - B*cos(t)", "0.2*tanh(50*dtheta)",
                           "t > 1 ? 0.5*sin(3*t) : 0"}) {
    Batch b = make_batch(text, 8, g, false);
    detail::ExpressionLanes lanes(b.ptr);
    EXPECT_EQ(lanes.groups(), 1) << text;
    EXPECT_EQ(lanes.wide_groups(), 1) << text;
    std::vector<unsigned char> want(8, 1);
    std::vector<double> out(8, 0.0);
    for (double t : {0.0, 0.37, 1.5, -2.0}) {
      for (auto& e : b.e) e->set(0, t);
      lanes.eval(want.data(), out.data());
      for (int l = 0; l < 8; ++l) EXPECT_TRUE(same_bits(out[l], b.e[l]->eval())) << text << " lane " << l;
    }
  }
}

TEST(ExpressionLanes, LanesThatBranchApartFallBackWithTheSameBits) {
  Grammar g(2);
  Batch b = make_batch("t > 1 ? A*sin(t) : B*cos(t)", 4, g, false);
  detail::ExpressionLanes lanes(b.ptr);
  std::vector<unsigned char> want(4, 1);
  std::vector<double> out(4, 0.0);
  const double ts[] = {0.5, 1.5, 2.0, -1.0};
  for (int l = 0; l < 4; ++l) b.e[l]->set(0, ts[l]);
  lanes.eval(want.data(), out.data());
  for (int l = 0; l < 4; ++l) EXPECT_TRUE(same_bits(out[l], b.e[l]->eval())) << l;
}

TEST(ExpressionLanes, EvalAllocatesLocksThrowsAndPrintsNothing) {
  Grammar g(3);
  Batch b = make_batch("A*sin(t)^2 - B*cos(t) + max(theta1, dtheta1) + (t > 1 ? 1 : 0) + t^3", 8, g, false);
  detail::ExpressionLanes lanes(b.ptr);
  std::vector<unsigned char> want(8, 1);
  std::vector<double> out(8, 0.0);
  set_variables(b, g);
  lanes.eval(want.data(), out.data());  // warm: the math memo's thread table
  rt::start();
  for (int k = 0; k < 10; ++k) {
    for (auto& e : b.e) e->set(0, 0.1 * k);
    lanes.eval(want.data(), out.data());
  }
  const rt::Counts counts = rt::stop();
  EXPECT_TRUE(counts.none()) << counts;
}

TEST(ExpressionLanes, EqualArgumentsOfOtherBitsAreCallsOfTheirOwn) {
  // A pure function's call is shared between lanes only at bitwise equal arguments: sin(-0) is
  // -0, not sin(0), and 1/sin(t) tells them apart; two NaNs of other signs likewise.
  Grammar g(4);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double ts[] = {0.0, -0.0, -0.0, 0.0, nan, -nan, 1.0, 1.0};
  for (const char* text :
       {"sin(t)", "1/sin(t)", "1/tan(t)", "1/atan(t)", "1/sqrt(t)", "-sin(t)*2", "t^(-1)", "t^(-3)"}) {
    Batch b = make_batch(text, 8, g, true);
    detail::ExpressionLanes lanes(b.ptr);
    std::vector<unsigned char> want(8, 1);
    std::vector<double> out(8, 0.0);
    for (int l = 0; l < 8; ++l) b.e[static_cast<std::size_t>(l)]->set(0, ts[l]);
    lanes.eval(want.data(), out.data());
    for (int l = 0; l < 8; ++l)
      EXPECT_TRUE(same_bits(out[static_cast<std::size_t>(l)], b.e[static_cast<std::size_t>(l)]->eval()))
          << text << " lane " << l;
  }
}
