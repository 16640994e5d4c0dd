#pragma once
// The reuse of a plant expression's value while the variables it reads are unchanged
// (detail::ExpressionMemo in mrm/plant/plant.hpp). Inline: eval_memo runs per joint at every stage.
#include <cstring>

#include "mrm/plant/plant.hpp"

namespace mrm::detail {

// A memo over the variables `e` reads (Expression::reads()), not yet valid.
inline ExpressionMemo make_memo(const Expression& e) {
  ExpressionMemo memo;
  for (const VariableBinding& v : e.reads()) memo.inputs.push_back(v.address);
  memo.last.assign(memo.inputs.size(), 0.0);
  return memo;
}

// e.eval(), or its last value when the inputs it reads are bitwise unchanged (a compiled
// muParser expression is a pure function of its variables).
inline double eval_memo(const Expression& e, ExpressionMemo& memo) noexcept {
  const std::size_t m = memo.inputs.size();
  if (memo.valid) {
    bool same = true;
    // Bitwise on purpose: -0.0 and 0.0, or two NaNs, may give other values.
    for (std::size_t k = 0; k < m && same; ++k)
      // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
      same = std::memcmp(memo.inputs[k], &memo.last[k], sizeof(double)) == 0;
    if (same) return memo.value;
  }
  for (std::size_t k = 0; k < m; ++k) memo.last[k] = *memo.inputs[k];
  memo.value = e.eval();
  memo.valid = true;
  return memo.value;
}

}  // namespace mrm::detail
