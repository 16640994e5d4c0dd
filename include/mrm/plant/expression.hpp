#pragma once
// A user expression (muParser), compiled once at construction and evaluated from bytecode with
// no string work and no allocation. Variables are slots owned by the Expression: write them with
// set(), then eval().
#include <memory>
#include <string>
#include <vector>

#include "mrm/core/source_location.hpp"

namespace mu {
class Parser;
class ParserBase;
}  // namespace mu

namespace mrm {

class Expression;
namespace detail {
// The compiled parser of `e`, whose bytecode eval() runs (src/plant/expression_lanes.hpp: the
// lanes-wide evaluation of one slot's expressions in a lockstep batch).
const mu::ParserBase& expression_parser(const Expression& e) noexcept;
}  // namespace detail

// A scenario's named parameter (`parameters:`): a constant every expression of the file may use.
struct NamedConstant {
  std::string name;
  double value = 0.0;
};

// Binds a variable name to a double that the caller owns and writes before eval().
struct VariableBinding {
  std::string name;
  double* address;
};

class Expression {
 public:
  // Compiles `text` over the named variables (all start at 0). The constant pi is known (and muParser's _pi, _e),
  // and so are `constants` (a scenario's parameters).
  // Throws InputError at `where` if the text does not parse, names an unknown variable or does
  // not evaluate to a finite number at all-zero inputs... (only parse errors; a NaN at zero inputs
  // is allowed, e.g. 1/t).
  Expression(const std::string& text, const std::vector<std::string>& variables, const SourceLocation& where,
             const std::vector<NamedConstant>& constants = {});
  // Same, over variables that live outside (e.g. a plant's state buffer shared by many
  // expressions, so that one write serves all). The addresses must outlive the Expression.
  Expression(const std::string& text, const std::vector<VariableBinding>& bindings, const SourceLocation& where,
             const std::vector<NamedConstant>& constants = {});
  ~Expression();
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;
  Expression(const Expression&) = delete;
  Expression& operator=(const Expression&) = delete;

  void set(int slot, double value) noexcept { vars_[static_cast<std::size_t>(slot)] = value; }
  double* slots() noexcept { return vars_.data(); }
  // Evaluates the bytecode; noexcept: muParser does not throw once compiled (a math error gives
  // NaN/inf, which the caller checks).
  double eval() const noexcept;
  const std::string& text() const noexcept { return text_; }
  // The variables the text reads (muParser's list at compile time, in its order: by name), each
  // with the address eval() reads it from: a slot of slots() or a bound address. Lets a caller
  // reuse a value while these inputs are unchanged.
  const std::vector<VariableBinding>& reads() const noexcept { return reads_; }

 private:
  friend const mu::ParserBase& detail::expression_parser(const Expression& e) noexcept;
  std::string text_;
  std::vector<double> vars_;
  std::vector<VariableBinding> reads_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Variable names a plant expression (disturbance, fault) may use, in slot order:
// t, theta, dtheta, tau (the joint's own), then theta1..thetaN, dtheta1..dthetaN.
std::vector<std::string> plant_expression_variables(int dof);

// Defines pi and `constants` in a muParser parser (every parser of user expressions uses it, so
// that they all know the same names).
void define_expression_constants(mu::Parser& parser, const std::vector<NamedConstant>& constants);

// Whether `name` is taken in expressions: a variable (t, theta, dtheta, tau, thetaN, dthetaN,
// tauN for any N), pi, or one of muParser's built-in constants and functions.
bool is_reserved_expression_name(const std::string& name);

}  // namespace mrm
