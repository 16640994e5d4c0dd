// `mrm-ftc campaign` through the command line: resuming after kill -9, refusing a changed file,
// no output on bad input, flat memory in the number of episodes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "temp_dir.hpp"

using mrm::test_support::read_file;
using mrm::test_support::TempDir;
namespace fs = std::filesystem;

namespace {

// The acceptance base scenario, shortened, with the robot path made absolute.
void write_base(const TempDir& dir, const std::string& duration) {
  std::string text = read_file(MRM_FIXTURES_DIR + "/campaign_base.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("duration: 2.0", "duration: " + duration);
  replace("robot: robots/", "robot: " + MRM_FIXTURES_DIR + "/robots/");
  dir.write("base.yaml", text);
}

std::string campaign_text(int episodes, const std::string& controllers = "[nn_itsmc, pid_smc]") {
  return "base: base.yaml\ncontrollers: " + controllers + "\nepisodes: " + std::to_string(episodes) +
         "\nseed: 11\nvary:\n  faults[0].at: { uniform: [0.05, 0.3] }\n  parameters.A: { uniform: [0.1, 0.4] }\n";
}

struct Child {
  pid_t pid;
};

// Starts `mrm-ftc campaign ARGS...` with stdout and stderr to files in dir.
Child start(const std::vector<std::string>& args, const fs::path& dir) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<std::string> all{MRM_CLI, "campaign"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::freopen((dir / "stdout.txt").c_str(), "w", stdout);
    std::freopen((dir / "stderr.txt").c_str(), "w", stderr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  return {pid};
}

// Exit code and peak resident memory (kB) of a finished child.
std::pair<int, long> wait_for(Child c) {
  int status = 0;
  rusage ru{};
  ::wait4(c.pid, &status, 0, &ru);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ru.ru_maxrss};
}

int run(const std::vector<std::string>& args, const fs::path& dir) { return wait_for(start(args, dir)).first; }

// The journal's row lines (they start with the episode number; the header lines name the
// campaign, the program and each file read).
long line_count(const fs::path& p) {
  std::ifstream in(p);
  long n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] >= '0' && line[0] <= '9';
  return n;
}

}  // namespace

TEST(CampaignCli, ResumeAfterKill9GivesTheUninterruptedBytes) {
  TempDir dir("campaign_cli");
  write_base(dir, "0.3");
  const std::string file = dir.write("c.yaml", campaign_text(40));
  const std::string full = (dir.path() / "full").string(), cut = (dir.path() / "cut").string();
  ASSERT_EQ(run({file, "--out", full, "--workers", "2", "--no-figures"}, dir.path()), 0)
      << read_file(dir.path() / "stderr.txt");
  ASSERT_TRUE(fs::exists(full + "/episodes.csv"));
  EXPECT_FALSE(fs::exists(dir.path() / ".full.mrm-campaign")) << "the journal is removed once the outputs are in place";

  // Kill -9 once the journal holds a few episodes (2 lines per episode).
  const Child c = start({file, "--out", cut, "--workers", "1", "--no-figures"}, dir.path());
  const fs::path journal = dir.path() / ".cut.mrm-campaign" / "journal";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (line_count(journal) < 2 * 5 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(c.pid, SIGKILL);
  EXPECT_EQ(wait_for(c).first, -1) << "the run ended before it was killed; nothing was tested";
  EXPECT_FALSE(fs::exists(cut + "/episodes.csv"));
  const long journal_lines = line_count(journal);
  ASSERT_GE(journal_lines, 10);
  ASSERT_LT(journal_lines, 2 * 40);

  // A changed campaign file is refused (exit 2), and the journal is kept for the real resume.
  const std::string original = read_file(file);
  dir.write("c.yaml", original + "# edited\n");
  EXPECT_EQ(run({file, "--out", cut, "--resume", "--no-figures"}, dir.path()), 2);
  EXPECT_NE(read_file(dir.path() / "stderr.txt").find("changed since"), std::string::npos)
      << read_file(dir.path() / "stderr.txt");
  EXPECT_FALSE(fs::exists(cut + "/episodes.csv"));
  dir.write("c.yaml", original);

  ASSERT_EQ(run({file, "--out", cut, "--resume", "--workers", "2", "--no-figures"}, dir.path()), 0)
      << read_file(dir.path() / "stderr.txt");
  const std::string err = read_file(dir.path() / "stderr.txt");
  const long done_before = journal_lines / 2;
  EXPECT_NE(err.find("resuming, " + std::to_string(done_before) + " of 40 episodes already done"), std::string::npos)
      << err;
  EXPECT_EQ(read_file(cut + "/episodes.csv"), read_file(full + "/episodes.csv"));
  EXPECT_EQ(read_file(cut + "/summary.json"), read_file(full + "/summary.json"));
  EXPECT_EQ(read_file(cut + "/summary.md"), read_file(full + "/summary.md"));
}

TEST(CampaignCli, AnInvalidDrawStopsBeforeAnythingIsWritten) {
  TempDir dir("campaign_cli");
  write_base(dir, "0.3");
  // About half the episodes draw a fraction beyond 1.
  const std::string file = dir.write("c.yaml",
                                     "base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 40\nseed: 3\nvary:\n"
                                     "  faults[0].fraction: { uniform: [0.5, 1.5] }\n");
  const std::string out = (dir.path() / "out").string();
  EXPECT_EQ(run({file, "--out", out, "--no-figures"}, dir.path()), 2);
  const std::string err = read_file(dir.path() / "stderr.txt");
  EXPECT_NE(err.find(file + ":6: faults[0].fraction: "), std::string::npos) << err;
  EXPECT_NE(err.find("(episode "), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir.path() / ".out.mrm-campaign"));
}

TEST(CampaignCli, PeakMemoryDoesNotGrowWithTheNumberOfEpisodes) {
  // 200 and 2000 episodes of 5 ms (50 periods): the per-episode scenario and simulator are
  // freed; what remains per episode is its row of metrics (~30 numbers).
#ifdef MRM_SANITIZED_BUILD
  GTEST_SKIP() << "AddressSanitizer's quarantine keeps freed memory resident: RSS is not the program's";
#endif
  TempDir dir("campaign_cli");
  write_base(dir, "0.005");
  long rss[2] = {0, 0};
  const int counts[2] = {200, 2000};
  for (int i = 0; i < 2; ++i) {
    const std::string file = dir.write("c" + std::to_string(i) + ".yaml", campaign_text(counts[i], "[pid_smc]"));
    const auto [rc, kb] = wait_for(
        start({file, "--out", (dir.path() / ("o" + std::to_string(i))).string(), "--workers", "2", "--no-figures"},
              dir.path()));
    ASSERT_EQ(rc, 0) << read_file(dir.path() / "stderr.txt");
    rss[i] = kb;
  }
  std::printf("peak RSS: %ld kB for %d episodes, %ld kB for %d\n", rss[0], counts[0], rss[1], counts[1]);
  // 1800 more episodes: the table (about 0.5 kB a row, kept to write the outputs) and its text.
  EXPECT_LT(rss[1] - rss[0], 4 * 1024) << "kB";
}

// Issue 18, class 3: --workers is 1 .. 1024 (bad input, exit 2); a thread that cannot start
// (here: an address space too small for 1024 stacks) is an error with exit code 1 and one
// message, after the threads already started are joined (it was std::terminate).
TEST(CampaignCli, LanesGiveTheBytesOfOneAtATimeAndBadLanesAreOneLineExit2) {
  TempDir dir("campaign_cli");
  write_base(dir, "0.05");
  const std::string file = dir.write("c.yaml", campaign_text(7));
  std::string first;
  // --lanes 1 (one at a time), the default (the processor's width), a partial batch, 2 workers.
  for (const std::vector<std::string>& extra :
       std::vector<std::vector<std::string>>{{"--lanes", "1", "--workers", "1"},
                                             {"--workers", "1"},
                                             {"--lanes", "3", "--workers", "1"},
                                             {"--lanes", "4", "--workers", "2"}}) {
    const std::string out = (dir.path() / ("out" + std::to_string(extra.size()) + extra[1])).string();
    std::vector<std::string> args{file, "--out", out, "--no-figures"};
    args.insert(args.end(), extra.begin(), extra.end());
    ASSERT_EQ(run(args, dir.path()), 0) << read_file(dir.path() / "stderr.txt");
    const std::string csv = read_file(fs::path(out) / "episodes.csv");
    if (first.empty()) first = csv;
    EXPECT_EQ(csv, first) << out;
  }
  const std::string out = (dir.path() / "bad").string();
  for (const char* n : {"0", "257", "-1", "x", "99999999999"}) {
    EXPECT_EQ(run({file, "--out", out, "--lanes", n, "--no-figures"}, dir.path()), 2) << n;
    const std::string err = read_file(dir.path() / "stderr.txt");
    EXPECT_NE(err.find("--lanes: a whole number of episodes per batch from 1 to 256"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(CampaignCli, WorkersBeyondTheLimitOrThatCannotStartAreErrorsNotAborts) {
  TempDir dir("campaign_cli");
  write_base(dir, "0.001");
  const std::string file = dir.write("c.yaml", campaign_text(2000, "[pid_smc]"));
  const std::string out = (dir.path() / "out").string();
  for (const char* n : {"0", "1025", "100000", "99999999999"}) {
    EXPECT_EQ(run({file, "--out", out, "--workers", n, "--no-figures"}, dir.path()), 2) << n;
    const std::string err = read_file(dir.path() / "stderr.txt");
    EXPECT_NE(err.find("from 1 to 1024"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
#ifdef MRM_SANITIZED_BUILD
  GTEST_SKIP() << "a sanitizer's runtime needs more address space than the limit set below";
#endif
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit limit{1UL << 30, 1UL << 30};  // 1 GB: the program, but not 1024 stacks of 8 MB
    if (setrlimit(RLIMIT_AS, &limit) != 0) std::_Exit(126);
    std::string cli = MRM_CLI, cmd = "campaign", o = "--out", w = "--workers", k = "1024", nf = "--no-figures";
    std::string f = file, d = out;
    char* argv[] = {cli.data(), cmd.data(), f.data(), o.data(), d.data(), w.data(), k.data(), nf.data(), nullptr};
    std::freopen((dir.path() / "stdout.txt").c_str(), "w", stdout);
    std::freopen((dir.path() / "stderr.txt").c_str(), "w", stderr);
    ::execv(argv[0], argv);
    std::_Exit(127);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string err = read_file(dir.path() / "stderr.txt");
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << ": " << err;
  EXPECT_EQ(WEXITSTATUS(status), 1) << err;
  EXPECT_NE(err.find("could not start worker thread"), std::string::npos) << err;
  EXPECT_EQ(err.find("terminate called"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
}
