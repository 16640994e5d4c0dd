#pragma once
// Private helpers shared by the campaign's source files (not installed).
#include <cstdint>
#include <string>
#include <string_view>

namespace mrm {

// Shortest text that reads back as the same double (fmt "{}"), e.g. "0.35", "1e-05".
std::string fmt_number(double x);

// FNV-1a, 64 bits: fingerprints of file bytes and checksums of journal lines.
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnvOffset) {
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace mrm
