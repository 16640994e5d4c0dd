// `mrm-ftc simulate --out DIR` killed at random moments: after every kill DIR holds the previous
// run's complete pair or the new run's complete pair (the summary belongs to the trajectory
// beside it), nothing else; SIGTERM and SIGINT leave no staging directory; the next run removes
// what a kill -9 left.
//
// MRM_TEST_CLI=path runs the random-kill test against another build (e.g. main's before the
// transaction: it fails there on the temporary files left in DIR).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "temp_dir.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string cli() {
  const char* v = std::getenv("MRM_TEST_CLI");
  return v && *v ? std::string(v) : MRM_CLI;
}

// The open-loop acceptance scenario with another duration, written into dir.
std::string scenario(const mrm::test_support::TempDir& dir, const std::string& name, double duration) {
  std::string text = mrm::test_support::read_file(std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml");
  const std::string robot = "robot: robots/";
  text.replace(text.find(robot), robot.size(), "robot: " + std::string(MRM_FIXTURES_DIR) + "/robots/");
  const std::string dur = "duration: 0.5";
  text.replace(text.find(dur), dur.size(), "duration: " + std::to_string(duration));
  return dir.write(name, text);
}

pid_t start(const std::string& scenario_path, const fs::path& out) {
  const std::string exe = cli();
  std::fflush(stdout);  // the child would write our buffered text again
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGINT, SIG_DFL);  // an ignored signal would stay ignored across exec
    ::signal(SIGTERM, SIG_DFL);
    if (std::freopen("/dev/null", "w", stdout) == nullptr || std::freopen("/dev/null", "w", stderr) == nullptr)
      ::_exit(126);
    ::execl(exe.c_str(), exe.c_str(), "simulate", scenario_path.c_str(), "--out", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

std::set<std::string> staging_dirs(const fs::path& parent) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(parent))
    if (e.path().filename().string().find(".mrm-staging-") != std::string::npos) out.insert(e.path().string());
  return out;
}

bool wait_until_staging_has_rows(const fs::path& parent) {
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (Clock::now() < deadline) {
    for (const auto& s : staging_dirs(parent)) {
      std::error_code ec;
      if (fs::file_size(fs::path(s) / "trajectory.csv", ec) > 4096 && !ec) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

struct Pair {
  std::string trajectory, summary;
  bool operator==(const Pair& o) const { return trajectory == o.trajectory && summary == o.summary; }
};

// DIR's content, or a description of what is wrong with it (files other than the pair and our
// marker; a summary that does not belong to the trajectory beside it).
std::string check_pair(const fs::path& dir, Pair& pair) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.insert(e.path().lexically_relative(dir).string());
  names.erase(".mrm-output");
  if (names != std::set<std::string>{"summary.json", "trajectory.csv"}) {
    std::string s = "DIR holds:";
    for (const auto& n : names) s += " " + n;
    return s;
  }
  pair = {mrm::test_support::read_file(dir / "trajectory.csv"), mrm::test_support::read_file(dir / "summary.json")};
  const nlohmann::json j = nlohmann::json::parse(pair.summary, nullptr, false);
  if (j.is_discarded() || !j.contains("steps")) return "summary.json is not a complete summary";
  const long steps = j["steps"].get<long>();
  std::stringstream ss(pair.trajectory);
  std::string line, last;
  long rows = -1;  // the header
  while (std::getline(ss, line)) {
    ++rows;
    last = line;
  }
  const double t_last = std::stod(last.substr(0, last.find(',')));
  if (rows != steps / 10 + 1 || std::abs(t_last - steps * 1e-4) > 1e-9)
    return "summary.json (" + std::to_string(steps) + " steps) does not belong to trajectory.csv (" +
           std::to_string(rows) + " rows, last t " + std::to_string(t_last) + ")";
  return "";
}

// A short complete run into out; its pair.
Pair complete_run(const mrm::test_support::TempDir& tmp, const fs::path& out, const std::string& name) {
  EXPECT_EQ(wait_for(start(scenario(tmp, name, 0.01), out)), 0);
  Pair p;
  EXPECT_EQ(check_pair(out, p), "");
  return p;
}

long steps_of(const Pair& p) { return nlohmann::json::parse(p.summary)["steps"].get<long>(); }

}  // namespace

TEST(OutputKill, EveryKillLeavesTheOldPairOrTheNewPair) {
  mrm::test_support::TempDir tmp("mrm_kill");
  const fs::path out = tmp.path() / "out";
  Pair old = complete_run(tmp, out, "first.yaml");

  // Each run has its own duration (20 + i ms, steps = 200 + 10 i), so the summary says which run
  // wrote it. Kill moments are spread over [0, 1.2 x a run's wall time] so that some runs finish.
  const auto t0 = Clock::now();
  ASSERT_EQ(wait_for(start(scenario(tmp, "probe.yaml", 0.08), out)), 0);
  const double run_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  ASSERT_EQ(check_pair(out, old), "");
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> moment(0.0, 1.2 * run_us);
  int kept_old = 0, took_new = 0;
  constexpr int kKills = 60;
  for (int i = 0; i < kKills; ++i) {
    SCOPED_TRACE("kill " + std::to_string(i));
    const long new_steps = 200 + 10 * i;
    const pid_t pid = start(scenario(tmp, "s" + std::to_string(i) + ".yaml", new_steps * 1e-4), out);
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(moment(rng))));
    ::kill(pid, SIGKILL);
    wait_for(pid);
    Pair now;
    const std::string problem = check_pair(out, now);
    ASSERT_EQ(problem, "");
    if (now == old) {
      ++kept_old;
    } else {
      ASSERT_EQ(steps_of(now), new_steps) << "neither the old pair nor this run's";
      ++took_new;
    }
    old = now;
  }
  std::printf("%d kills: %d left the old pair, %d the new pair (run %.0f us); %zu kill -9 leftovers beside DIR\n",
              kKills, kept_old, took_new, run_us, staging_dirs(tmp.path()).size());
  // The next complete run removes every leftover of the killed ones.
  complete_run(tmp, out, "last.yaml");
  EXPECT_EQ(staging_dirs(tmp.path()), std::set<std::string>{});
}

TEST(OutputKill, SigtermAndSigintLeaveNoStagingDirectoryAndDirUnchanged) {
  mrm::test_support::TempDir tmp("mrm_kill");
  const fs::path out = tmp.path() / "out";
  const Pair before = complete_run(tmp, out, "first.yaml");
  const std::string long_run = scenario(tmp, "long.yaml", 60.0);
  for (int sig : {SIGTERM, SIGINT}) {
    SCOPED_TRACE(sig);
    const pid_t pid = start(long_run, out);
    ASSERT_TRUE(wait_until_staging_has_rows(tmp.path()));
    ::kill(pid, sig);
    const int status = wait_for(pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;  // still dies by the signal
    EXPECT_EQ(staging_dirs(tmp.path()), std::set<std::string>{});
    Pair now;
    ASSERT_EQ(check_pair(out, now), "");
    EXPECT_TRUE(now == before);
  }
}

TEST(OutputKill, TheNextRunRemovesWhatAKill9Left) {
  mrm::test_support::TempDir tmp("mrm_kill");
  const fs::path out = tmp.path() / "out";
  const pid_t pid = start(scenario(tmp, "long.yaml", 60.0), out);
  ASSERT_TRUE(wait_until_staging_has_rows(tmp.path()));
  ::kill(pid, SIGKILL);
  wait_for(pid);
  EXPECT_EQ(staging_dirs(tmp.path()).size(), 1u) << "kill -9 leaves its staging directory";
  EXPECT_FALSE(fs::exists(out));
  complete_run(tmp, out, "short.yaml");
  EXPECT_EQ(staging_dirs(tmp.path()), std::set<std::string>{});
}
