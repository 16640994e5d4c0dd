// OutputTransaction: DIR changes only at commit, as a whole; foreign files are refused; no
// staging directory outlives the transaction, and a dead process's leftover is removed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "mrm/core/input_error.hpp"
#include "mrm/output/output_transaction.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using mrm::OutputTransaction;

namespace {

// Every file under dir (relative generic paths) with its content.
std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (!e.is_directory())
      out.insert(e.path().lexically_relative(dir).generic_string() + "=" + mrm::test_support::read_file(e.path()));
  return out;
}

// Names in parent that are staging directories.
std::set<std::string> staging_dirs(const fs::path& parent) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(parent))
    if (e.path().filename().string().find(".mrm-staging-") != std::string::npos)
      out.insert(e.path().filename().string());
  return out;
}

void commit_files(const fs::path& dir, const std::set<std::pair<std::string, std::string>>& files) {
  OutputTransaction tx(dir.string());
  for (const auto& [name, text] : files) tx.write_text(name, text);
  tx.commit();
}

}  // namespace

TEST(OutputTransaction, NewDirectoryAppearsWholeAtCommitWithSubdirectoriesAndAMarker) {
  mrm::test_support::TempDir tmp("mrm_tx");
  const fs::path dir = tmp.path() / "a" / "b" / "out";
  {
    OutputTransaction tx(dir.string());
    tx.write_text("summary.json", "{}\n");
    std::ofstream(tx.temp_path("figures/rmse.png")) << "png";
    std::ofstream(fs::path(tx.staging_dir()) / "by_script.txt") << "s";  // made by other means: included
    EXPECT_FALSE(fs::exists(dir));
    EXPECT_EQ(fs::path(tx.staging_dir()).parent_path(), fs::absolute(dir).parent_path());
    tx.commit();
  }
  EXPECT_EQ(listing(dir), (std::set<std::string>{
                              "summary.json={}\n", "figures/rmse.png=png", "by_script.txt=s",
                              ".mrm-output=# mrm-ftc output directory: the files it wrote (a later run may replace "
                              "exactly these)\nby_script.txt\nfigures/rmse.png\nsummary.json\n"}));
  EXPECT_TRUE(staging_dirs(dir.parent_path()).empty());
}

TEST(OutputTransaction, WithoutCommitNothingChanges) {
  mrm::test_support::TempDir tmp("mrm_tx");
  const fs::path fresh = tmp.path() / "new" / "deeper" / "out";
  {
    OutputTransaction tx(fresh.string());
    tx.write_text("x.txt", "x");
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "new")) << "parents made for the transaction are removed again";

  const fs::path dir = tmp.path() / "out";
  commit_files(dir, {{"x.txt", "old"}});
  const auto before = listing(dir);
  {
    OutputTransaction tx(dir.string());
    tx.write_text("x.txt", "new");
    tx.write_text("y/z.txt", "new");
  }
  EXPECT_EQ(listing(dir), before);
  EXPECT_TRUE(staging_dirs(tmp.path()).empty());
}

TEST(OutputTransaction, CommitReplacesTheWholeContent) {
  mrm::test_support::TempDir tmp("mrm_tx");
  const fs::path dir = tmp.path() / "out";
  commit_files(dir, {{"x.txt", "old"}, {"figures/old.png", "o"}});
  commit_files(dir, {{"x.txt", "new"}});
  std::set<std::string> names;
  for (const auto& f : listing(dir)) names.insert(f.substr(0, f.find('=')));
  EXPECT_EQ(names, (std::set<std::string>{".mrm-output", "x.txt"}));  // figures/old.png went with the old content
  EXPECT_EQ(mrm::test_support::read_file(dir / "x.txt"), "new");
  EXPECT_TRUE(staging_dirs(tmp.path()).empty());
}

TEST(OutputTransaction, AnEmptyDirectoryIsReplacedAndASymbolicLinkIsFollowed) {
  mrm::test_support::TempDir tmp("mrm_tx");
  fs::create_directories(tmp.path() / "empty");
  commit_files(tmp.path() / "empty", {{"x.txt", "1"}});
  EXPECT_EQ(mrm::test_support::read_file(tmp.path() / "empty" / "x.txt"), "1");
  fs::create_directory_symlink("empty", tmp.path() / "link");
  commit_files(tmp.path() / "link", {{"x.txt", "2"}});
  EXPECT_TRUE(fs::is_symlink(tmp.path() / "link"));
  EXPECT_EQ(mrm::test_support::read_file(tmp.path() / "empty" / "x.txt"), "2");
}

TEST(OutputTransaction, RefusesADirectoryWithFilesItDidNotWrite) {
  mrm::test_support::TempDir tmp("mrm_tx");
  const fs::path dir = tmp.path() / "out";
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / "notes.txt") << "mine";
  try {
    OutputTransaction tx(dir.string());
    FAIL() << "accepted a directory holding the user's file";
  } catch (const mrm::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("command line: --out: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"" + dir.string() + "\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sub/notes.txt"), std::string::npos) << e.what();
  }
  EXPECT_EQ(mrm::test_support::read_file(dir / "sub" / "notes.txt"), "mine");
  EXPECT_TRUE(staging_dirs(tmp.path()).empty());

  // A directory we wrote, with a file added later: refused too.
  const fs::path ours = tmp.path() / "ours";
  commit_files(ours, {{"x.txt", "old"}});
  std::ofstream(ours / "added.txt") << "user";
  EXPECT_THROW(OutputTransaction tx(ours.string()), mrm::InputError);

  std::ofstream(tmp.path() / "file") << "f";
  EXPECT_THROW(OutputTransaction tx((tmp.path() / "file").string()), mrm::InputError);
  EXPECT_THROW(OutputTransaction tx(""), mrm::InputError);
  EXPECT_THROW(OutputTransaction tx("/"), mrm::InputError);
}

TEST(OutputTransaction, AFileAddedWhileItRunsMakesCommitFailWithDirUnchanged) {
  mrm::test_support::TempDir tmp("mrm_tx");
  const fs::path dir = tmp.path() / "out";
  commit_files(dir, {{"x.txt", "old"}});
  {
    OutputTransaction tx(dir.string());
    tx.write_text("x.txt", "new");
    std::ofstream(dir / "late.txt") << "user";
    EXPECT_THROW(tx.commit(), mrm::InputError);
  }
  EXPECT_EQ(mrm::test_support::read_file(dir / "x.txt"), "old");
  EXPECT_EQ(mrm::test_support::read_file(dir / "late.txt"), "user");
  EXPECT_TRUE(staging_dirs(tmp.path()).empty());
}

TEST(OutputTransaction, RemovesTheStagingDirectoriesOfDeadProcessesOnly) {
  mrm::test_support::TempDir tmp("mrm_tx");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // now a dead PID (reuse within this test is unlikely)
  const std::string dead = "out.mrm-staging-" + std::to_string(child) + "-0";
  const std::string alive = "out.mrm-staging-1-0";                                // PID 1 exists
  const std::string other = "other.mrm-staging-" + std::to_string(child) + "-0";  // another DIR's
  for (const auto& d : {dead, alive, other}) tmp.write(d + "/trajectory.csv", "big");
  OutputTransaction tx((tmp.path() / "out").string());
  const auto left = staging_dirs(tmp.path());
  EXPECT_EQ(left.count(dead), 0u);
  EXPECT_EQ(left.count(alive), 1u);
  EXPECT_EQ(left.count(other), 1u);
}

TEST(OutputTransaction, NamesMustStayInsideTheDirectory) {
  mrm::test_support::TempDir tmp("mrm_tx");
  OutputTransaction tx((tmp.path() / "out").string());
  for (const char* bad : {"", "/etc/x", "../x", "a/../../x", "./x", ".mrm-output"})
    EXPECT_THROW(tx.temp_path(bad), std::invalid_argument) << bad;
  EXPECT_NO_THROW(tx.temp_path("figures/deep/x.png"));
}

TEST(OutputTransaction, ErrorsNameDirNotTheStagingDirectory) {
  mrm::test_support::TempDir tmp("mrm_tx");
  const fs::path dir = tmp.path() / "out";
  OutputTransaction tx(dir.string());
  tx.write_text("a", "file");
  try {
    tx.write_text("a/b.txt", "x");  // a/ is a file
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir.string() + "/a/b.txt"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("mrm-staging"), std::string::npos) << e.what();
  }
}
