#pragma once
// Private helpers shared by the campaign's source files (not installed).
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace mrm {

// `workers` threads (0: the hardware threads; the calling thread is one of them) run body(i) for
// each i from next() (a thread-safe counter; < 0: none left). The first exception stops the
// others from taking more and is rethrown.
void parallel_for(int workers, const std::function<long()>& next, const std::function<void(long)>& body);

// Shortest text that reads back as the same double (fmt "{}"), e.g. "0.35", "1e-05".
std::string fmt_number(double x);

// SplitMix64's output function: seeds of independent random streams from (seed, index).
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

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
