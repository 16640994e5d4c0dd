// Reference derivatives computed from q(t) alone agree with the analytic ones.
#include <gtest/gtest.h>

#include <cmath>

#include "mrm/core/input_error.hpp"
#include "mrm/simulation/reference.hpp"

using namespace mrm;

TEST(Reference, DerivativesOfThePaperTrajectoryBelow1e8) {
  // Paper Eq. (33).
  ReferenceSpec spec;
  spec.given = true;
  spec.q = {"0.6*sin(1.5*t) + 0.5*sin(0.5*t)", "0.5*sin(0.4*t) + 0.5*(cos(2*t) - 1)", "0.6*sin(2*t) - 0.4*sin(t)"};
  Reference ref(spec, 3);
  Eigen::VectorXd q(3), dq(3), ddq(3);
  double worst_dq = 0, worst_ddq = 0;
  for (double t = 0.0; t <= 20.0; t += 0.0137) {
    ref.evaluate(t, q, dq, ddq);
    const double dq_exact[3] = {0.9 * std::cos(1.5 * t) + 0.25 * std::cos(0.5 * t),
                                0.2 * std::cos(0.4 * t) - std::sin(2 * t), 1.2 * std::cos(2 * t) - 0.4 * std::cos(t)};
    const double ddq_exact[3] = {-1.35 * std::sin(1.5 * t) - 0.125 * std::sin(0.5 * t),
                                 -0.08 * std::sin(0.4 * t) - 2 * std::cos(2 * t),
                                 -2.4 * std::sin(2 * t) + 0.4 * std::sin(t)};
    for (int i = 0; i < 3; ++i) {
      worst_dq = std::max(worst_dq, std::abs(dq[i] - dq_exact[i]));
      worst_ddq = std::max(worst_ddq, std::abs(ddq[i] - ddq_exact[i]));
    }
  }
  std::printf("max derivative errors: dq %.2e, ddq %.2e\n", worst_dq, worst_ddq);
  EXPECT_LT(worst_dq, 1e-8);
  EXPECT_LT(worst_ddq, 1e-8);
}

TEST(Reference, GivenDerivativesAreUsedAsWritten) {
  ReferenceSpec spec;
  spec.given = true;
  spec.q = {"t^2"};
  spec.dq = {"7"};  // deliberately inconsistent: the user's word wins
  spec.ddq = {"-3"};
  Reference ref(spec, 1);
  Eigen::VectorXd q(1), dq(1), ddq(1);
  ref.evaluate(2.0, q, dq, ddq);
  EXPECT_DOUBLE_EQ(q[0], 4.0);
  EXPECT_DOUBLE_EQ(dq[0], 7.0);
  EXPECT_DOUBLE_EQ(ddq[0], -3.0);
}

TEST(Reference, UnknownVariableIsAnInputError) {
  ReferenceSpec spec;
  spec.given = true;
  spec.q = {"sin(theta)"};
  spec.where = {"s.yaml", 4, "reference.q"};
  EXPECT_THROW(Reference(spec, 1), InputError);
}

TEST(Reference, GridSweepAgreesWithDirectEvaluation) {
  // evaluate_at_step reuses the difference samples between neighbouring instants; in a sweep
  // (and after a jump back) it must give what evaluate gives, to round-off.
  ReferenceSpec spec;
  spec.given = true;
  spec.q = {"0.6*sin(1.5*t) + 0.5*sin(0.5*t)", "0.5*sin(0.4*t) + 0.5*(cos(2*t) - 1)"};
  Reference grid(spec, 2), direct(spec, 2);
  Eigen::VectorXd q(2), dq(2), ddq(2), q0(2), dq0(2), ddq0(2);
  const double step = 1e-4;
  double worst = 0.0;
  auto compare = [&](long k) {
    grid.evaluate_at_step(k, step, q, dq, ddq);
    direct.evaluate(k * step, q0, dq0, ddq0);
    worst = std::max(
        {worst, (q - q0).cwiseAbs().maxCoeff(), (dq - dq0).cwiseAbs().maxCoeff(), (ddq - ddq0).cwiseAbs().maxCoeff()});
  };
  for (long k = 0; k < 30000; ++k) compare(k);
  for (long k : {5L, 123456L, 17L, -400L}) compare(k);
  for (long k = -399; k < 50; ++k) compare(k);  // a sweep again after the jump, through k = 0 (its slot 0)
  std::printf("max grid-vs-direct difference: %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);
}

TEST(Reference, GridFallsBackWhenTheStepDoesNotDivideTheDifferenceStep) {
  ReferenceSpec spec;
  spec.given = true;
  spec.q = {"sin(t)"};
  Reference ref(spec, 1);
  Eigen::VectorXd q(1), dq(1), ddq(1);
  ref.evaluate_at_step(1000, 3e-4, q, dq, ddq);  // 1e-2 / 3e-4 is not whole
  EXPECT_NEAR(dq[0], std::cos(0.3), 1e-9);
  EXPECT_NEAR(ddq[0], -std::sin(0.3), 1e-8);
}

TEST(Reference, SameValuesWhenTheTextsAndTheParametersTheyReadAreTheSame) {
  // Lockstep shares one evaluation among lanes whose references say same_values_as: the same
  // texts, and the same bits of the parameters they read. "i" is a substring of "sin" but not read.
  ReferenceSpec spec;
  spec.given = true;
  spec.q = {"0.5*sin(W*t)", "A2*t"};
  const std::vector<NamedConstant> base{{"A", 0.3}, {"W", 1.5}, {"i", 2.0}, {"A2", 0.1}};
  Reference a(spec, 2, base);
  ASSERT_EQ(a.parameters_read().size(), 2u);
  EXPECT_EQ(a.parameters_read()[0].name, "W");
  EXPECT_EQ(a.parameters_read()[1].name, "A2");
  auto with = [&](const char* name, double v) {
    std::vector<NamedConstant> c = base;
    for (auto& x : c)
      if (x.name == name) x.value = v;
    return c;
  };
  EXPECT_TRUE(a.same_values_as(Reference(spec, 2, with("A", 0.9))));  // A is not read
  EXPECT_TRUE(a.same_values_as(Reference(spec, 2, with("i", 0.9))));
  EXPECT_FALSE(a.same_values_as(Reference(spec, 2, with("W", 2.0))));
  EXPECT_FALSE(a.same_values_as(Reference(spec, 2, with("A2", -0.1))));
  EXPECT_FALSE(a.same_values_as(Reference(spec, 2, with("W", 1.5 + 1e-15))));  // bits, not tolerance
  ReferenceSpec other = spec;
  other.q[0] = "0.5*sin(W*t) ";
  EXPECT_FALSE(a.same_values_as(Reference(other, 2, base)));
  other = spec;
  other.dq = {"0.5*W*cos(W*t)", "A2"};
  EXPECT_FALSE(a.same_values_as(Reference(other, 2, base)));
  EXPECT_TRUE(Reference(other, 2, base).same_values_as(Reference(other, 2, with("A", 0.0))));
  // The grid step matters (it picks the difference samples).
  Reference b(spec, 2, base), c(spec, 2, base);
  b.prepare_grid(1e-4);
  EXPECT_FALSE(b.same_values_as(c));
  c.prepare_grid(1e-4);
  EXPECT_TRUE(b.same_values_as(c));
  // Without a reference: all the same.
  EXPECT_TRUE(Reference(ReferenceSpec{}, 2).same_values_as(Reference(ReferenceSpec{}, 2, base)));
  EXPECT_FALSE(a.same_values_as(Reference(ReferenceSpec{}, 2)));
}
