// libFuzzer target: an expression text through the expression compiler, over the variables a
// plant expression of a 3-joint arm may read (a superset of the reference's `t`), then evaluated
// at zero and at a few other inputs (eval() must not throw or crash whatever it computes).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "mrm/plant/expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> variables = mrm::plant_expression_variables(3);
  const std::string text = mrm_fuzz::as_text(data, size);
  mrm_fuzz::expect_only_input_errors([&] {
    mrm::Expression e(text, variables, {"fuzz.yaml", 1, "expr"});
    volatile double sink = e.eval();
    for (double x : {-1.5, 1e300, -0.0}) {
      for (int k = 0; k < static_cast<int>(variables.size()); ++k) e.set(k, x);
      sink = e.eval();
    }
    (void)sink;
  });
  return 0;
}
