#pragma once
// The reuse of a plant expression's value while the variables it reads are unchanged
// (detail::ExpressionMemo in mrm/plant/plant.hpp). Inline: eval_memo runs per joint at every stage.
#include <bit>
#include <cstdint>

#include "mrm/plant/plant.hpp"

namespace mrm::detail {

// A memo over the variables `e` reads (Expression::reads()), not yet valid.
inline ExpressionMemo make_memo(const Expression& e) {
  ExpressionMemo memo;
  for (const VariableBinding& v : e.reads()) memo.inputs.push_back(v.address);
  memo.last.assign(memo.inputs.size(), 0.0);
  return memo;
}

// Whether memo holds the value at the inputs' present bits (then in `value`). Bitwise on purpose:
// -0.0 and 0.0, or two NaNs, may give other values.
inline bool memo_holds(const ExpressionMemo& memo, double& value) noexcept {
  if (!memo.valid) return false;
  const std::size_t m = memo.inputs.size();
  for (std::size_t k = 0; k < m; ++k)
    if (std::bit_cast<std::uint64_t>(*memo.inputs[k]) != std::bit_cast<std::uint64_t>(memo.last[k])) return false;
  value = memo.value;
  return true;
}

// Records `value` as the expression's at the inputs' present bits.
inline void memo_store(ExpressionMemo& memo, double value) noexcept {
  const std::size_t m = memo.inputs.size();
  for (std::size_t k = 0; k < m; ++k) memo.last[k] = *memo.inputs[k];
  memo.value = value;
  memo.valid = true;
}

// e.eval(), or its last value when the inputs it reads are bitwise unchanged (a compiled
// muParser expression is a pure function of its variables).
inline double eval_memo(const Expression& e, ExpressionMemo& memo) noexcept {
  double value = 0.0;
  if (memo_holds(memo, value)) return value;
  value = e.eval();
  memo_store(memo, value);
  return value;
}

}  // namespace mrm::detail
