#include "mrm/core/number_text.hpp"

#include <fmt/core.h>

namespace mrm {

std::string fmt_number(double x) { return fmt::format("{}", x); }

}  // namespace mrm
