#include "mrm/expression.hpp"

#include <muParser.h>

#include <cmath>

#include "mrm/io/input_error.hpp"

namespace mrm {

struct Expression::Impl {
  mu::Parser parser;
};

namespace {
void compile(mu::Parser& parser, const std::string& text, const std::vector<VariableBinding>& bindings,
             const SourceLocation& where) {
  try {
    parser.DefineConst("pi", M_PI);
    for (const auto& b : bindings) parser.DefineVar(b.name, b.address);
    parser.SetExpr(text);
    (void)parser.Eval();  // parses and builds the bytecode now; later evals only run it
  } catch (const mu::Parser::exception_type& e) {
    std::string allowed;
    for (const auto& b : bindings) allowed += (allowed.empty() ? "" : ", ") + b.name;
    const std::string problem = e.GetCode() == mu::ecUNASSIGNABLE_TOKEN
                                    ? "unknown variable or function \"" + e.GetToken() + "\""
                                    : e.GetMsg();
    throw InputError(where, "a valid expression of " + (allowed.empty() ? std::string("no variables") : allowed) +
                                "; \"" + text + "\": " + problem);
  }
}
}  // namespace

Expression::Expression(const std::string& text, const std::vector<std::string>& variables,
                       const SourceLocation& where)
    : text_(text), vars_(variables.size(), 0.0), impl_(std::make_unique<Impl>()) {
  std::vector<VariableBinding> bindings;
  for (std::size_t k = 0; k < variables.size(); ++k) bindings.push_back({variables[k], &vars_[k]});
  compile(impl_->parser, text, bindings, where);
}

Expression::Expression(const std::string& text, const std::vector<VariableBinding>& bindings,
                       const SourceLocation& where)
    : text_(text), impl_(std::make_unique<Impl>()) {
  compile(impl_->parser, text, bindings, where);
}

Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

double Expression::eval() const noexcept {
  try {
    return impl_->parser.Eval();
  } catch (...) {
    return std::nan("");
  }
}

std::vector<std::string> plant_expression_variables(int dof) {
  std::vector<std::string> v{"t", "theta", "dtheta", "tau"};
  for (int j = 1; j <= dof; ++j) v.push_back("theta" + std::to_string(j));
  for (int j = 1; j <= dof; ++j) v.push_back("dtheta" + std::to_string(j));
  return v;
}

}  // namespace mrm
