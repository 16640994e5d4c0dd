// sha256_hex against Python's hashlib on messages of every padding case: empty, one byte, 55 and
// 56 bytes (the length field fits in the last block or not), 63, 64, 65 (a block boundary), 119,
// 120, and 1000 bytes ("abc...zab..." of that length).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "mrm/core/hashing.hpp"

namespace {

std::string letters(std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s.push_back(static_cast<char>('a' + i % 26));
  return s;
}

TEST(Sha256, MatchesHashlibOnEveryPaddingCase) {
  const std::vector<std::pair<std::size_t, const char*>> expected = {
      {0, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"},
      {1, "ca978112ca1bbdcafac231b39a23dc4da786eff8147c4e72b9807785afee48bb"},
      {55, "595615dbe4f0f407ae397d08b4c2cb870cb9b0e11937416f950c5160acf9c005"},
      {56, "784f623b787495078e93ff28a25b581df0584055a7e71d8cd90c454716b92f51"},
      {63, "5ca3e1ef5207490eac01a795e5cc94d59582a5118bf9534665c8668d87aa647c"},
      {64, "2fcd5a0d60e4c941381fcc4e00a4bf8be422c3ddfafb93c809e8d1e2bfffae8e"},
      {65, "1b3cd1877ab2f2f19f7be001722554f336cb799df0329de0bb4c118dc6abc06d"},
      {119, "faef67da856d6fd9c8d12f9ed0a4fefd3cf0ce085ab43e2907418d457e3c354b"},
      {120, "c9512b08619c19fbb503c7da6b46ef20301e5f7a7a5f43989182398536f5c5c8"},
      {1000, "915e53a44c18b19bb06ba5b3f5fcaf1dc4651e8404c63425cfc6174e74659d87"},
  };
  for (const auto& [n, digest] : expected) EXPECT_EQ(mrm::sha256_hex(letters(n)), digest) << n << " bytes";
}

}  // namespace
