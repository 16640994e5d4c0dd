// The expressions' math memo (src/plant/math_memo.hpp): a pure-function cache, so every value is
// bitwise what muParser's built-in gives, for any argument; the expressions go through it; muParser's
// constant folding and the reserved names are unchanged; each thread has its own.
#include <gtest/gtest.h>
#include <muParser.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "mrm/plant/expression.hpp"
#include "plant/math_memo.hpp"

using namespace mrm;
using detail::MathFunction;

namespace {

struct Named {
  const char* name;
  MathFunction f;
  double (*memo)(double);
};
// Every memoised function under each of its muParser names.
const std::vector<Named> kFunctions = {
    {"sin", MathFunction::sin, &detail::math_memo<MathFunction::sin>},
    {"cos", MathFunction::cos, &detail::math_memo<MathFunction::cos>},
    {"tan", MathFunction::tan, &detail::math_memo<MathFunction::tan>},
    {"asin", MathFunction::asin, &detail::math_memo<MathFunction::asin>},
    {"acos", MathFunction::acos, &detail::math_memo<MathFunction::acos>},
    {"atan", MathFunction::atan, &detail::math_memo<MathFunction::atan>},
    {"sinh", MathFunction::sinh, &detail::math_memo<MathFunction::sinh>},
    {"cosh", MathFunction::cosh, &detail::math_memo<MathFunction::cosh>},
    {"tanh", MathFunction::tanh, &detail::math_memo<MathFunction::tanh>},
    {"exp", MathFunction::exp, &detail::math_memo<MathFunction::exp>},
    {"log", MathFunction::log, &detail::math_memo<MathFunction::log>},
    {"ln", MathFunction::log, &detail::math_memo<MathFunction::log>},
    {"log10", MathFunction::log10, &detail::math_memo<MathFunction::log10>},
};

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
double from_bits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// Arguments where a memo keyed on anything but the bits, or a libm difference, would show: signed
// zeros, denormals, the extremes, infinities, NaNs of several payloads and both signs, domain
// edges (asin, acos, log), overflow and underflow of exp, sinh, cosh, huge trigonometric
// arguments, neighbours one ulp apart, and values that round to the same float.
std::vector<double> hard_arguments() {
  using L = std::numeric_limits<double>;
  std::vector<double> v = {0.0,
                           -0.0,
                           L::denorm_min(),
                           -L::denorm_min(),
                           L::min(),
                           -L::min(),
                           L::min() / 3,
                           L::max(),
                           -L::max(),
                           L::infinity(),
                           -L::infinity(),
                           L::quiet_NaN(),
                           -L::quiet_NaN(),
                           from_bits(0x7ff8000000000001ULL),
                           from_bits(0xfff80000deadbeefULL),
                           from_bits(0x7ff0000000000001ULL),  // signalling
                           L::epsilon(),
                           1.0,
                           -1.0,
                           std::nextafter(1.0, 2.0),
                           std::nextafter(1.0, 0.0),
                           std::nextafter(-1.0, -2.0),
                           0.5,
                           M_PI,
                           -M_PI,
                           M_PI / 2,
                           3 * M_PI / 2,
                           1e22,
                           -1e22,
                           1e300,
                           709.782712893384,
                           709.79,
                           710.0,
                           -708.4,
                           -745.1,
                           -746.0,
                           1e-300,
                           20.0,
                           -20.0,
                           0.1,
                           0.30000000000000004,
                           0.3};
  // Neighbours of an ordinary argument: a memo keyed on the value rounded to float, or on fewer
  // bits, would give one of them the other's value.
  for (int k = 0; k < 4; ++k) v.push_back(std::nextafter(v.back(), 1.0));
  v.push_back(static_cast<double>(static_cast<float>(1.2345)));
  v.push_back(std::nextafter(v.back(), 2.0));
  return v;
}

void expect_same_bits(double got, double want, const char* name, double x) {
  EXPECT_EQ(bits(got), bits(want)) << name << "(" << x << " = 0x" << std::hex << bits(x) << "): got " << got
                                   << ", want " << want;
}

// muParser's own built-in, for the value it gives today.
class BuiltIn {
 public:
  explicit BuiltIn(const std::string& name) {
    p_.DefineVar("x", &x_);
    p_.SetExpr(name + "(x)");
    (void)p_.Eval();
  }
  double operator()(double x) {
    x_ = x;
    return p_.Eval();
  }

 private:
  mu::Parser p_;
  double x_ = 0.0;
};

}  // namespace

TEST(MathMemo, HardArgumentsGiveTheBuiltInsBitsOnMissAndHit) {
  const std::vector<double> args = hard_arguments();
  for (const Named& fn : kFunctions) {
    BuiltIn builtin(fn.name);
    detail::clear_math_memo();
    for (int pass = 0; pass < 2; ++pass)  // the first pass fills the memo, the second reads it
      for (double x : args) {
        const double want = builtin(x);
        expect_same_bits(detail::math_direct(fn.f, x), want, fn.name, x);
        expect_same_bits(fn.memo(x), want, fn.name, x);
      }
  }
}

TEST(MathMemo, FunctionsInterleavedOnTheSameArgumentsKeepTheirOwnValues) {
  // sin(x), cos(x), tan(x), ... of one x, in turn, twice: a memo whose entry ignored the function
  // would give cos(x) sin(x)'s value.
  detail::clear_math_memo();
  for (int pass = 0; pass < 3; ++pass)
    for (double x : hard_arguments())
      for (const Named& fn : kFunctions) expect_same_bits(fn.memo(x), detail::math_direct(fn.f, x), fn.name, x);
}

TEST(MathMemo, RandomBitsAndRepeatedValuesGiveTheDirectCallsBits) {
  std::mt19937_64 rng(23);
  std::vector<double> pool;  // a pool larger than the memo: hits, collisions and evictions
  for (int k = 0; k < 3 * detail::kMathMemoEntries; ++k)
    pool.push_back(std::uniform_real_distribution<double>(-4.0, 4.0)(rng));
  detail::clear_math_memo();
  long compared = 0;
  for (int k = 0; k < 400000; ++k) {
    const Named& fn = kFunctions[rng() % kFunctions.size()];
    const double x = (k % 2 == 0) ? from_bits(rng()) : pool[rng() % pool.size()];
    const double got = fn.memo(x), want = detail::math_direct(fn.f, x);
    if (bits(got) != bits(want)) {
      expect_same_bits(got, want, fn.name, x);
      break;
    }
    ++compared;
  }
  EXPECT_EQ(compared, 400000);
}

TEST(MathMemo, ExpressionsGoThroughTheMemoAndGiveTheBuiltInsBits) {
  // Several expressions over the same t (as the joints' disturbances and the lanes of a batch):
  // each value is the plain muParser parser's, and the memo holds what they computed.
  const SourceLocation where{"test", 0, "expr"};
  const std::vector<std::string> texts = {"0.3*sin(t) - 0.2*cos(t)^2", "0.3*sin(t)^2 - 0.2*cos(t)",
                                          "tan(t) + asin(t/10) + acos(t/10) + atan(t)",
                                          "sinh(t) + cosh(t) + tanh(t) + exp(-t) + log(t) + ln(t+1) + log10(t)"};
  std::vector<Expression> ours;
  std::vector<mu::Parser> plain(texts.size());
  double t = 0.0;
  for (std::size_t k = 0; k < texts.size(); ++k) {
    ours.emplace_back(texts[k], std::vector<std::string>{"t"}, where);
    plain[k].DefineVar("t", &t);
    plain[k].SetExpr(texts[k]);
  }
  std::mt19937_64 rng(7);
  for (int step = 0; step < 2000; ++step) {
    t = step % 3 == 0 ? from_bits(rng()) : step * 1e-3;
    for (std::size_t k = 0; k < texts.size(); ++k) {
      ours[k].set(0, t);
      const double got = ours[k].eval(), want = plain[k].Eval();
      ASSERT_EQ(bits(got), bits(want)) << texts[k] << " at t = " << t;
    }
  }
  detail::clear_math_memo();
  ours[0].set(0, 0.25);
  (void)ours[0].eval();
  EXPECT_TRUE(detail::math_memo_holds(MathFunction::sin, 0.25));
  EXPECT_TRUE(detail::math_memo_holds(MathFunction::cos, 0.25));
  EXPECT_FALSE(detail::math_memo_holds(MathFunction::tan, 0.25));
  EXPECT_FALSE(detail::math_memo_holds(MathFunction::sin, -0.25));
}

TEST(MathMemo, ConstantFoldingIsKept) {
  // muParser folds a call with constant arguments into one value at compile time when the function
  // allows it: the memo's functions give the same bytecode as the built-ins, and the same value.
  for (const std::string text :
       {"sin(0.5)", "cos(1)*x + exp(2)", "log(3) + ln(3) + log10(3) + tanh(0.1)*x", "sin(x)", "sin(cos(0.2)) + x"}) {
    double x = 0.7;
    mu::Parser builtin, memo;
    detail::define_math_memo_functions(memo);
    for (mu::Parser* p : {&builtin, &memo}) {
      p->DefineVar("x", &x);
      p->SetExpr(text);
    }
    const double want = builtin.Eval(), got = memo.Eval();
    EXPECT_EQ(bits(got), bits(want)) << text;
    EXPECT_EQ(memo.GetByteCode().GetSize(), builtin.GetByteCode().GetSize()) << text;
  }
  // (The comparison means something: a folded call is shorter than one that reads a variable.)
  double x = 0.5;
  mu::Parser folded, not_folded;
  detail::define_math_memo_functions(folded);
  detail::define_math_memo_functions(not_folded);
  folded.SetExpr("sin(0.5)");
  not_folded.DefineVar("x", &x);
  not_folded.SetExpr("sin(x)");
  EXPECT_EQ(folded.Eval(), not_folded.Eval());
  EXPECT_LT(folded.GetByteCode().GetSize(), not_folded.GetByteCode().GetSize());
}

TEST(MathMemo, RedefiningTheBuiltInsAddsNoNameAndReservesTheSame) {
  mu::Parser builtin, memo;
  detail::define_math_memo_functions(memo);
  std::vector<std::string> a, b;
  for (const auto& [n, cb] : builtin.GetFunDef()) a.push_back(n);
  for (const auto& [n, cb] : memo.GetFunDef()) b.push_back(n);
  EXPECT_EQ(a, b);
  for (const Named& fn : kFunctions) {
    EXPECT_TRUE(is_reserved_expression_name(fn.name)) << fn.name;
    EXPECT_NE(memo.GetFunDef().at(fn.name).GetAddr(), builtin.GetFunDef().at(fn.name).GetAddr()) << fn.name;
  }
  for (const std::string& n : a) EXPECT_TRUE(is_reserved_expression_name(n)) << n;
  EXPECT_FALSE(is_reserved_expression_name("sine"));
  EXPECT_FALSE(is_reserved_expression_name("A"));
}

TEST(MathMemo, EachThreadHasItsOwn) {
  // Two threads at once, each over its own arguments (ThreadSanitizer sees a shared table), and
  // the main thread's memo is untouched by theirs.
  detail::clear_math_memo();
  (void)detail::math_memo<MathFunction::sin>(0.125);
  bool seen_main = true;
  auto work = [&seen_main](std::uint64_t seed, bool check_main, long* mismatches) {
    if (check_main) seen_main = detail::math_memo_holds(MathFunction::sin, 0.125);
    std::mt19937_64 rng(seed);
    for (int k = 0; k < 100000; ++k) {
      const Named& fn = kFunctions[rng() % kFunctions.size()];
      const double x = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
      if (bits(fn.memo(x)) != bits(detail::math_direct(fn.f, x))) ++*mismatches;
    }
  };
  long m1 = 0, m2 = 0;
  std::thread a(work, 1, true, &m1), b(work, 2, false, &m2);
  a.join();
  b.join();
  EXPECT_EQ(m1, 0);
  EXPECT_EQ(m2, 0);
  EXPECT_FALSE(seen_main);  // a fresh thread's memo is empty
  EXPECT_TRUE(detail::math_memo_holds(MathFunction::sin, 0.125));
}
