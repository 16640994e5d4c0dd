// Issue 18's hardening, classes 2, 5 and 9 (classes 1 and the no-shell check: tests/no_shell.sh):
//  - writes never go through a planted symbolic link (mrm/core/no_follow.hpp): the journal, the
//    staging files, a trajectory, a temporary, the campaign's state directory;
//  - one writer per --out (mrm/core/run_lock.hpp): a second transaction or a second mrm-ftc run on
//    the same DIR is refused naming the first one's pid and command, and cannot delete its journal;
//  - --resume is refused when any file the interrupted run read changed (the URDF a robot file
//    names, a shipped model's bytes) or another program wrote the journal.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "mrm/campaign/job.hpp"
#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/no_follow.hpp"
#include "mrm/core/run_lock.hpp"
#include "mrm/output/output_transaction.hpp"
#include "mrm/output/run_output.hpp"
#include "temp_dir.hpp"

using mrm::CampaignJob;
using mrm::CampaignJobHooks;
using mrm::InputError;
using mrm::OutputTransaction;
using mrm::test_support::read_file;
using mrm::test_support::TempDir;
namespace fs = std::filesystem;
namespace core = mrm::core;

namespace {

const std::string kVictimText = "the user's own file\n";

// A file outside every output, and a link to it planted at `at`.
std::string plant_link(const TempDir& dir, const fs::path& at) {
  const std::string victim = dir.write("victim.txt", kVictimText);
  fs::create_directories(at.parent_path());
  fs::create_symlink(victim, at);
  return victim;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A campaign on the UR5 read from its URDF (copies in dir), 6 episodes of 0.02 s.
std::string write_urdf_campaign(const TempDir& dir) {
  const std::string models = MRM_SOURCE_DIR + "/models";
  dir.write("ur5.urdf", read_file(models + "/urdf/ur5_robot.urdf"));
  std::string robot = read_file(models + "/ur5.yaml");
  const std::string from = "urdf: urdf/ur5_robot.urdf";
  robot.replace(robot.find(from), from.size(), "urdf: ur5.urdf");
  dir.write("ur5.yaml", robot);
  dir.write("base.yaml",
            "robot: ur5.yaml\nsimulation: { duration: 0.02, control_period: 1.0e-3 }\n"
            "reference: { q: ['0.1*sin(t)', '0', '0', '0', '0', '0'] }\ncontroller: { type: pid_smc }\n");
  return dir.write("c.yaml",
                   "base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 6\nseed: 1\n"
                   "vary:\n  robot.motor.rotor_inertia: { uniform: [1.0e-5, 4.0e-5] }\n");
}

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted by the test") {}
};

// Runs the campaign into out and stops it (an exception from the hook) after 2 episodes: the
// journal stays beside out, as after a kill.
void run_and_interrupt(const std::string& file, const std::string& out) {
  CampaignJob job{file, out, 1, false, false};
  CampaignJobHooks hooks;
  int episodes = 0;
  hooks.on_episode = [&](const std::vector<mrm::EpisodeRow>&) {
    if (++episodes == 2) throw Interrupted();
  };
  EXPECT_THROW(mrm::run_campaign_job(job, hooks), Interrupted);
  ASSERT_TRUE(fs::exists(mrm::campaign_state_dir(out) + "/journal"));
  ASSERT_FALSE(fs::exists(out));
}

std::string resume_message(const std::string& file, const std::string& out) {
  return message_of([&] { mrm::run_campaign_job(CampaignJob{file, out, 1, true, false}); });
}

}  // namespace

// ---- class 2: no write through a planted link ----

TEST(NoFollow, WritesDoNotFollowALinkAtTheFileOrItsDirectory) {
  TempDir dir("no_follow");
  const std::string victim = plant_link(dir, dir.path() / "out" / "file.txt");
  for (const auto mode : {core::WriteMode::truncate, core::WriteMode::append, core::WriteMode::create_new}) {
    const std::string m =
        message_of([&] { core::write_file((dir.path() / "out" / "file.txt").string(), "X", mode, "FILE"); });
    EXPECT_NE(m.find("cannot write FILE: it is a symbolic link (not followed)"), std::string::npos) << m;
  }
  EXPECT_EQ(read_file(victim), kVictimText);
  // A link as the file's directory.
  fs::create_directories(dir.path() / "real");
  fs::create_symlink(dir.path() / "real", dir.path() / "linked");
  const std::string m = message_of(
      [&] { core::write_file((dir.path() / "linked" / "new.txt").string(), "X", core::WriteMode::truncate); });
  EXPECT_NE(m.find("is a symbolic link (not followed)"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(dir.path() / "real" / "new.txt"));
  // A plain file is written, truncated and appended to.
  const std::string plain = (dir.path() / "plain.txt").string();
  core::write_file(plain, "ab", core::WriteMode::create_new);
  core::write_file(plain, "c", core::WriteMode::append);
  EXPECT_EQ(read_file(plain), "abc");
  EXPECT_THROW(core::write_file(plain, "d", core::WriteMode::create_new), std::runtime_error);  // O_EXCL
  core::write_file(plain, "d", core::WriteMode::truncate);
  EXPECT_EQ(read_file(plain), "d");
}

TEST(NoFollow, StagingFilesAndTrajectoriesAreNotWrittenThroughALink) {
  TempDir dir("no_follow");
  OutputTransaction tx((dir.path() / "out").string());
  const std::string victim = plant_link(dir, fs::path(tx.staging_dir()) / "summary.json");
  EXPECT_THROW(tx.write_text("summary.json", "{}"), std::runtime_error);
  EXPECT_EQ(read_file(victim), kVictimText);
  fs::create_symlink(victim, fs::path(tx.staging_dir()) / "trajectory.csv");
  EXPECT_THROW(mrm::CsvTrajectoryWriter w(tx.staging_dir() + "/trajectory.csv"), std::runtime_error);
  EXPECT_EQ(read_file(victim), kVictimText);
  // The marker, written at commit.
  fs::remove(fs::path(tx.staging_dir()) / "summary.json");
  fs::remove(fs::path(tx.staging_dir()) / "trajectory.csv");
  fs::create_symlink(victim, fs::path(tx.staging_dir()) / OutputTransaction::kMarkerName);
  EXPECT_THROW(tx.commit(), std::runtime_error);
  EXPECT_EQ(read_file(victim), kVictimText);
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(NoFollow, AStagingDirectoryPlantedAsALinkIsRemovedNotFollowed) {
  TempDir dir("no_follow");
  // A "leftover" staging directory of a dead process, and one of this process's next name: links
  // to a directory of the user's. The transaction removes the links, never what they point to.
  fs::create_directories(dir.path() / "precious");
  const std::string kept = dir.write("precious/keep.txt", kVictimText);
  fs::create_symlink(dir.path() / "precious", dir.path() / "out.mrm-staging-999999999-0");
  for (int seq = 0; seq < 64; ++seq)
    fs::create_symlink(dir.path() / "precious",
                       dir.path() / ("out.mrm-staging-" + std::to_string(::getpid()) + "-" + std::to_string(seq)));
  {
    OutputTransaction tx((dir.path() / "out").string());
    EXPECT_FALSE(fs::is_symlink(tx.staging_dir()));
    tx.write_text("a.txt", "new");
    tx.commit();
  }
  EXPECT_EQ(read_file(kept), kVictimText);
  EXPECT_EQ(read_file(dir.path() / "out" / "a.txt"), "new");
  EXPECT_FALSE(fs::exists(dir.path() / "precious" / "a.txt"));
}

TEST(NoFollow, ACampaignJournalPlantedAsALinkIsNotWritten) {
  TempDir dir("no_follow");
  const std::string file = write_urdf_campaign(dir);
  const std::string out = (dir.path() / "out").string();
  const std::string victim = plant_link(dir, dir.path() / ".out.mrm-campaign" / "journal");
  const std::string m = message_of([&] { mrm::run_campaign_job(CampaignJob{file, out, 1, false, false}); });
  EXPECT_NE(m.find("cannot write the campaign journal"), std::string::npos) << m;
  EXPECT_NE(m.find("symbolic link"), std::string::npos) << m;
  EXPECT_EQ(read_file(victim), kVictimText);
  EXPECT_FALSE(fs::exists(out));
}

TEST(NoFollow, AStateDirectoryMustBeARealDirectoryOfTheUsers) {
  TempDir dir("no_follow");
  const std::string file = write_urdf_campaign(dir);
  const std::string out = (dir.path() / "out").string();
  // A link as the state directory (to a directory holding a "journal"): refused, with or without --resume.
  fs::create_directories(dir.path() / "elsewhere");
  const std::string victim = dir.write("elsewhere/journal", kVictimText);
  fs::create_symlink(dir.path() / "elsewhere", dir.path() / ".out.mrm-campaign");
  for (const bool resume : {false, true}) {
    const std::string m = message_of([&] { mrm::run_campaign_job(CampaignJob{file, out, 1, resume, false}); });
    EXPECT_NE(m.find(".out.mrm-campaign: it is a symbolic link"), std::string::npos) << m;
  }
  EXPECT_EQ(read_file(victim), kVictimText);
  EXPECT_TRUE(fs::exists(dir.path() / "elsewhere" / "journal"));  // nor removed
  fs::remove(dir.path() / ".out.mrm-campaign");
  // A file there.
  dir.write(".out.mrm-campaign", "x");
  EXPECT_NE(resume_message(file, out).find("it is not a directory"), std::string::npos);
  fs::remove(dir.path() / ".out.mrm-campaign");
  // Another user's (needs root to make one).
  if (::geteuid() == 0) {
    fs::create_directories(dir.path() / ".out.mrm-campaign");
    ASSERT_EQ(::chown((dir.path() / ".out.mrm-campaign").c_str(), 65534, 65534), 0);
    const std::string m = resume_message(file, out);
    EXPECT_NE(m.find("is owned by user 65534, not by this user"), std::string::npos) << m;
  }
}

// ---- class 5: one writer per DIR ----

TEST(RunLock, ASecondTransactionOnTheSameDirIsRefusedNamingTheFirst) {
  TempDir dir("run_lock");
  const std::string out = (dir.path() / "sub" / "out").string();
  {
    OutputTransaction first(out);
    first.write_text("a.txt", "first");
    try {
      OutputTransaction second(out);
      ADD_FAILURE() << "a second writer of the same DIR was not refused";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(out + " is being written by pid " + std::to_string(::getpid()) + " (test_hardening"),
                std::string::npos)
          << m;
    }
    // Through a link to it too.
    fs::create_symlink(out, dir.path() / "link");
    EXPECT_THROW(OutputTransaction((dir.path() / "link").string()), InputError);
    first.commit();
  }
  EXPECT_EQ(read_file(out + "/a.txt"), "first");
  EXPECT_FALSE(fs::exists(dir.path() / "sub" / ".out.mrm-lock")) << "the lock file is removed at the end";
  OutputTransaction again(out);  // free again
  again.write_text("a.txt", "again");
  again.commit();
  EXPECT_EQ(read_file(out + "/a.txt"), "again");
}

TEST(RunLock, TheLockFileIsNotWrittenThroughALink) {
  TempDir dir("run_lock");
  const std::string victim = plant_link(dir, dir.path() / ".out.mrm-lock");
  EXPECT_THROW(OutputTransaction((dir.path() / "out").string()), std::runtime_error);
  EXPECT_EQ(read_file(victim), kVictimText);
}

namespace {

pid_t start_cli(const std::vector<std::string>& args, const fs::path& out_file, const fs::path& err_file) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<std::string> all{MRM_CLI};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!std::freopen(out_file.c_str(), "w", stdout) || !std::freopen(err_file.c_str(), "w", stderr)) std::_Exit(126);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(RunLock, TwoCampaignsOnOneDirTheSecondIsRefusedAndTheFirstResumable) {
  TempDir dir("run_lock");
  std::string base = read_file(MRM_FIXTURES_DIR + "/campaign_base.yaml");
  base.replace(base.find("duration: 2.0"), 13, "duration: 0.5");
  base.replace(base.find("robot: robots/"), 14, "robot: " + MRM_FIXTURES_DIR + "/robots/");
  dir.write("base.yaml", base);
  const std::string file =
      dir.write("c.yaml",
                "base: base.yaml\ncontrollers: [nn_itsmc, pid_smc]\nepisodes: 400\nseed: 11\nvary:\n"
                "  faults[0].at: { uniform: [0.05, 0.3] }\n");
  const std::string out = (dir.path() / "out").string();
  const pid_t first = start_cli({"campaign", file, "--out", out, "--workers", "1", "--no-figures"},
                                dir.path() / "first.out", dir.path() / "first.err");
  const fs::path journal = dir.path() / ".out.mrm-campaign" / "journal";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (!fs::exists(journal) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(journal)) << read_file(dir.path() / "first.err");
  // The second one, while the first runs: refused at once, exit 2, naming the first.
  const pid_t second = start_cli({"campaign", file, "--out", out, "--workers", "1", "--no-figures"},
                                 dir.path() / "second.out", dir.path() / "second.err");
  EXPECT_EQ(wait_exit(second), 2);
  const std::string err = read_file(dir.path() / "second.err");
  EXPECT_NE(err.find(out + " is being written by pid " + std::to_string(first) + " (mrm-ftc campaign " + file),
            std::string::npos)
      << err;
  EXPECT_TRUE(fs::exists(journal)) << "the refused run touched the first one's journal";
  // So is any other command writing it.
  const pid_t sim =
      start_cli({"simulate", dir.path() / "base.yaml", "--out", out}, dir.path() / "sim.out", dir.path() / "sim.err");
  EXPECT_EQ(wait_exit(sim), 2) << read_file(dir.path() / "sim.err");
  // The first, killed: its journal is there for --resume (nobody deleted it).
  ::kill(first, SIGKILL);
  EXPECT_EQ(wait_exit(first), -1) << "the first run ended before it was killed; nothing was tested";
  ASSERT_TRUE(fs::exists(journal));
  EXPECT_FALSE(fs::exists(out));
}

// ---- class 9: --resume after a file changed ----

TEST(ResumeIdentity, AChangedUrdfIsRefusedNamingIt) {
  TempDir dir("resume_identity");
  const std::string file = write_urdf_campaign(dir);
  const std::string out = (dir.path() / "out").string();
  const std::string full = (dir.path() / "full").string();
  mrm::run_campaign_job(CampaignJob{file, full, 1, false, false});
  run_and_interrupt(file, out);
  const std::string urdf = read_file(dir.path() / "ur5.urdf");
  dir.write("ur5.urdf", urdf + "<!-- edited -->\n");
  const std::string m = resume_message(file, out);
  EXPECT_NE(m.find("ur5.urdf changed since"), std::string::npos) << m;
  EXPECT_NE(m.find("run without --resume"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(out));
  // Back as it was: the resume goes on, to the uninterrupted bytes.
  dir.write("ur5.urdf", urdf);
  const auto r = mrm::run_campaign_job(CampaignJob{file, out, 1, true, false});
  EXPECT_EQ(r.already, 2);
  EXPECT_EQ(read_file(out + "/episodes.csv"), read_file(full + "/episodes.csv"));
}

TEST(ResumeIdentity, AShippedModelIsHashedByItsBytes) {
  TempDir dir("resume_identity");
  // A "shipped" model directory of our own (MRM_MODELS_DIR), the robot named by its name.
  fs::create_directories(dir.path() / "models");
  dir.write("models/arm3.yaml", read_file(MRM_FIXTURES_DIR + "/robots/mrm3_viscous.yaml"));
  std::string base = read_file(MRM_FIXTURES_DIR + "/campaign_base.yaml");
  base.replace(base.find("duration: 2.0"), 13, "duration: 0.05");
  base.replace(base.find("robot: robots/mrm3_viscous.yaml"), 31, "robot: arm3");
  dir.write("base.yaml", base);
  const std::string file = dir.write("c.yaml",
                                     "base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 6\nseed: 2\nvary:\n"
                                     "  parameters.A: { uniform: [0.1, 0.4] }\n");
  const char* old = std::getenv("MRM_MODELS_DIR");
  const std::string saved = old ? old : "";
  ::setenv("MRM_MODELS_DIR", (dir.path() / "models").c_str(), 1);
  const std::string out = (dir.path() / "out").string();
  run_and_interrupt(file, out);
  const std::string model = read_file(dir.path() / "models" / "arm3.yaml");
  dir.write("models/arm3.yaml", model + "# edited\n");
  const std::string m = resume_message(file, out);
  EXPECT_NE(m.find("arm3.yaml changed since"), std::string::npos) << m;
  dir.write("models/arm3.yaml", model);
  EXPECT_EQ(mrm::run_campaign_job(CampaignJob{file, out, 1, true, false}).already, 2);
  if (old)
    ::setenv("MRM_MODELS_DIR", saved.c_str(), 1);
  else
    ::unsetenv("MRM_MODELS_DIR");
}

TEST(ResumeIdentity, AJournalOfAnotherProgramIsRefused) {
  TempDir dir("resume_identity");
  const std::string file = write_urdf_campaign(dir);
  const std::string out = (dir.path() / "out").string();
  run_and_interrupt(file, out);
  // The program line rewritten, with a valid checksum: as if another build had written it.
  const fs::path journal = mrm::campaign_state_dir(out) + "/journal";
  std::string text = read_file(journal);
  const std::size_t start = text.find('\n') + 1, end = text.find('\n', start);
  ASSERT_EQ(text.compare(start, 8, "program "), 0) << text.substr(0, 300);
  const std::string body = "program 0.0.1 feedbeef";
  char sum[32];
  std::snprintf(sum, sizeof sum, " *%016llx", static_cast<unsigned long long>(mrm::fnv1a64(body)));
  text.replace(start, end - start, body + sum);
  { std::ofstream(journal, std::ios::binary) << text; }
  const std::string m = resume_message(file, out);
  EXPECT_NE(m.find("written by mrm-ftc 0.0.1 (revision feedbeef)"), std::string::npos) << m;
  // A journal of the previous format (2).
  text = read_file(journal);
  const std::string first = "mrm-campaign-journal 2" + text.substr(22, text.find(" *") - 22);
  std::snprintf(sum, sizeof sum, " *%016llx", static_cast<unsigned long long>(mrm::fnv1a64(first)));
  text.replace(0, text.find('\n'), first + sum);
  { std::ofstream(journal, std::ios::binary) << text; }
  const std::string m2 = resume_message(file, out);
  EXPECT_NE(m2.find("written by an older mrm-ftc"), std::string::npos) << m2;
}
