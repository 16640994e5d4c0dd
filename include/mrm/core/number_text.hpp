#pragma once
// Numbers as text in every output and message that must read back exactly.
#include <string>

namespace mrm {

// Shortest text that reads back as the same double (fmt "{}"), e.g. "0.35", "1e-05".
std::string fmt_number(double x);

}  // namespace mrm
