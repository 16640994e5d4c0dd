// Expression::reads(): the variables an expression reads, with the addresses eval() reads them
// from (the plant reuses a value while these are unchanged, so a missing one would go stale).
#include <gtest/gtest.h>

#include <algorithm>

#include "mrm/plant/expression.hpp"

using namespace mrm;

namespace {
std::vector<std::string> names(const Expression& e) {
  std::vector<std::string> v;
  for (const VariableBinding& b : e.reads()) v.push_back(b.name);
  return v;
}
const SourceLocation where{"test", 0, "expr"};
}  // namespace

TEST(ExpressionReads, ListsExactlyTheVariablesTheTextNames) {
  const Expression e("sin(theta2) + 0.5*t*t", plant_expression_variables(3), where);
  EXPECT_EQ(names(e), (std::vector<std::string>{"t", "theta2"}));  // muParser's order: by name
  const Expression none("2*pi", plant_expression_variables(3), where);
  EXPECT_TRUE(none.reads().empty());
}

TEST(ExpressionReads, AddressesAreTheSlotsEvalReads) {
  Expression e("theta + 10*dtheta3", plant_expression_variables(3), where);
  ASSERT_EQ(e.reads().size(), 2u);
  for (const VariableBinding& b : e.reads()) *b.address = b.name == "theta" ? 1.0 : 2.0;
  EXPECT_DOUBLE_EQ(e.eval(), 21.0);
}

TEST(ExpressionReads, BoundAddressesAreReportedAsBound) {
  double x = 3.0, y = 4.0;
  const Expression e("y*y", std::vector<VariableBinding>{{"x", &x}, {"y", &y}}, where);
  ASSERT_EQ(e.reads().size(), 1u);
  EXPECT_EQ(e.reads()[0].name, "y");
  EXPECT_EQ(e.reads()[0].address, &y);
  EXPECT_DOUBLE_EQ(e.eval(), 16.0);
}

TEST(ExpressionReads, SurviveAMove) {
  Expression a("dtheta1", plant_expression_variables(2), where);
  Expression b = std::move(a);
  ASSERT_EQ(b.reads().size(), 1u);
  *b.reads()[0].address = 7.0;
  EXPECT_DOUBLE_EQ(b.eval(), 7.0);
}
