#pragma once
// Hashes with fixed, documented outputs (the same on every platform): seeds of random streams and
// fingerprints of file bytes.
#include <cstdint>
#include <string>
#include <string_view>

namespace mrm {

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

// SHA-256 of the bytes as 64 lowercase hex digits (what `sha256sum` prints): the digests of the
// files an output was made from (its provenance block).
std::string sha256_hex(std::string_view bytes);

}  // namespace mrm
