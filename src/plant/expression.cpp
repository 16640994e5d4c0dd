#include "mrm/plant/expression.hpp"

#include <muParser.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "math_memo.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/words.hpp"

namespace mrm {

namespace detail {
void define_math_memo_functions(mu::Parser& parser) {
  // DefineFun on a defined name replaces its callback (muParser's AddCallback assigns into the
  // function map; the name is no operator's, so no conflict is raised). The default allow-
  // optimisation flag, as for the built-ins: a call with constant arguments is still folded.
  parser.DefineFun("sin", &math_memo<MathFunction::sin>);
  parser.DefineFun("cos", &math_memo<MathFunction::cos>);
  parser.DefineFun("tan", &math_memo<MathFunction::tan>);
  parser.DefineFun("asin", &math_memo<MathFunction::asin>);
  parser.DefineFun("acos", &math_memo<MathFunction::acos>);
  parser.DefineFun("atan", &math_memo<MathFunction::atan>);
  parser.DefineFun("sinh", &math_memo<MathFunction::sinh>);
  parser.DefineFun("cosh", &math_memo<MathFunction::cosh>);
  parser.DefineFun("tanh", &math_memo<MathFunction::tanh>);
  parser.DefineFun("exp", &math_memo<MathFunction::exp>);
  parser.DefineFun("log", &math_memo<MathFunction::log>);
  parser.DefineFun("ln", &math_memo<MathFunction::log>);
  parser.DefineFun("log10", &math_memo<MathFunction::log10>);
}
}  // namespace detail

namespace {
// A parser with muParser's functions, operators and constants defined, its pure one-argument
// functions through the thread's math memo (math_memo.hpp): each Expression's parser is a copy of
// it (copying its tables costs less than defining them again).
const mu::Parser& prototype_parser() {
  static const mu::Parser prototype = [] {
    mu::Parser p;
    detail::define_math_memo_functions(p);
    return p;
  }();
  return prototype;
}
}  // namespace

struct Expression::Impl {
  mu::Parser parser{prototype_parser()};
};

namespace {
// Expressions must be pure: muParser's assignments (=, +=, -=, *=, /=) would write a variable
// that other expressions read. Every '=' that is not part of ==, <=, >= or != is one.
bool assigns(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '=') continue;
    if (i + 1 < text.size() && text[i + 1] == '=') {
      ++i;  // ==
      continue;
    }
    if (i > 0 && (text[i - 1] == '<' || text[i - 1] == '>' || text[i - 1] == '!')) continue;
    return true;
  }
  return false;
}

// "a, b, c": the items' names. (A loop, not std::views::transform: clang 14 cannot compile
// libstdc++ 12's <ranges>, and the sanitizer and fuzz builds use clang 14.)
template <class Named>
std::string names(const std::vector<Named>& items) {
  std::vector<std::string_view> v;
  v.reserve(items.size());
  for (const Named& i : items) v.emplace_back(i.name);
  return fmt::format("{}", fmt::join(v, ", "));
}

// Compiles and returns the variables the text reads.
std::vector<VariableBinding> compile(mu::Parser& parser, const std::string& text,
                                     const std::vector<VariableBinding>& bindings, const SourceLocation& where,
                                     const std::vector<NamedConstant>& constants) {
  try {
    define_expression_constants(parser, constants);
    for (const auto& b : bindings) parser.DefineVar(b.name, b.address);
    if (assigns(text))
      throw mu::ParserError("assignment ('=', '+=', ...) is not allowed: expressions are pure (compare with ==)");
    parser.SetExpr(text);
    // GetUsedVar() parses (undefined names ignored) and leaves the parser in its parse-on-eval
    // mode; the Eval after it parses again, reports what the evaluation sees (an unknown name
    // included) and builds the bytecode that later evals only run (allocating nothing). Two parses.
    const mu::varmap_type used = parser.GetUsedVar();
    (void)parser.Eval();
    // muParser's top-level comma gives several results ("1,2"); a function's argument commas do not.
    if (parser.GetNumResults() != 1)
      throw mu::ParserError("a single value, not a list (',' separates only a function's arguments)");
    std::vector<VariableBinding> reads;
    for (const auto& [name, address] : used) reads.push_back({name, address});
    return reads;
  } catch (const mu::Parser::exception_type& e) {
    std::string allowed = names(bindings);
    const std::string params = names(constants);
    if (!params.empty()) allowed += (allowed.empty() ? "the parameters " : " and the parameters ") + params;
    const std::string problem = e.GetCode() == mu::ecUNASSIGNABLE_TOKEN
                                    ? "unknown variable or function \"" + excerpt(e.GetToken()) + "\""
                                    : excerpt(e.GetMsg(), 2 * kExcerptChars);  // it may quote a long token
    throw InputError(where, "a valid expression of " + (allowed.empty() ? std::string("no variables") : allowed) +
                                "; \"" + excerpt(text) + "\": " + problem);
  }
}
}  // namespace

Expression::Expression(const std::string& text, const std::vector<std::string>& variables, const SourceLocation& where,
                       const std::vector<NamedConstant>& constants)
    : text_(text), vars_(variables.size(), 0.0), impl_(std::make_unique<Impl>()) {
  std::vector<VariableBinding> bindings;
  for (std::size_t k = 0; k < variables.size(); ++k) bindings.push_back({variables[k], &vars_[k]});
  reads_ = compile(impl_->parser, text, bindings, where, constants);
}

Expression::Expression(const std::string& text, const std::vector<VariableBinding>& bindings,
                       const SourceLocation& where, const std::vector<NamedConstant>& constants)
    : text_(text), impl_(std::make_unique<Impl>()) {
  reads_ = compile(impl_->parser, text, bindings, where, constants);
}

Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

const mu::ParserBase& detail::expression_parser(const Expression& e) noexcept { return e.impl_->parser; }

double Expression::eval() const noexcept {
  try {
    return impl_->parser.Eval();
  } catch (...) {
    return std::nan("");
  }
}

void define_expression_constants(mu::Parser& parser, const std::vector<NamedConstant>& constants) {
  parser.DefineConst("pi", M_PI);
  for (const NamedConstant& c : constants) parser.DefineConst(c.name, c.value);
}

bool is_reserved_expression_name(const std::string& name) {
  for (const char* var : {"dtheta", "theta", "tau"}) {  // with or without a joint number
    const std::size_t n = std::char_traits<char>::length(var);
    if (name.compare(0, n, var) == 0 && std::all_of(name.begin() + static_cast<std::ptrdiff_t>(n), name.end(),
                                                    [](unsigned char c) { return std::isdigit(c); }))
      return true;
  }
  if (name == "t" || name == "pi") return true;
  // muParser's built-in constants and functions, listed once (a Parser costs tens of microseconds
  // to construct, and campaigns check their parameters' names at every episode).
  static const std::vector<std::string> builtin_names = [] {
    const mu::Parser builtins;
    std::vector<std::string> names;
    for (const auto& [n, value] : builtins.GetConst()) names.push_back(n);
    for (const auto& [n, callback] : builtins.GetFunDef()) names.push_back(n);
    std::sort(names.begin(), names.end());
    return names;
  }();
  return std::binary_search(builtin_names.begin(), builtin_names.end(), name);
}

std::vector<std::string> plant_expression_variables(int dof) {
  std::vector<std::string> v{"t", "theta", "dtheta", "tau"};
  for (int j = 1; j <= dof; ++j) v.push_back("theta" + std::to_string(j));
  for (int j = 1; j <= dof; ++j) v.push_back("dtheta" + std::to_string(j));
  return v;
}

}  // namespace mrm
