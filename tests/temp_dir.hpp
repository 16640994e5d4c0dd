#pragma once
// A scratch directory per test (named after the test and the process), removed afterwards.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mrm::test_support {

// The whole content of a file ("" when it cannot be read).
inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `s` with the first `from` replaced by `to`; a test failure (and `s` unchanged) when `s` lacks it.
inline std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

class TempDir {
 public:
  explicit TempDir(const std::string& prefix) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (prefix + "_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  // Writes `text` to path()/name (creating subdirectories) and returns the file's path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  const std::filesystem::path& path() const { return path_; }
  // The acceptance campaign base scenario (tests/fixtures/campaign_base.yaml), shortened to
  // `duration` s and with its robot path made absolute, written as base.yaml; returns its path.
  std::string write_short_campaign_base(const std::string& duration) const {
    std::string text = read_file(MRM_FIXTURES_DIR + "/campaign_base.yaml");
    text = replaced(text, "duration: 2.0", "duration: " + duration);
    text = replaced(text, "robot: robots/", "robot: " + MRM_FIXTURES_DIR + "/robots/");
    return write("base.yaml", text);
  }

 private:
  std::filesystem::path path_;
};

}  // namespace mrm::test_support
