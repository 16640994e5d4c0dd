// ChildProcess (include/mrm/core/child_process.hpp): each guarantee of its header, with a child that
// would show its violation.
#include "mrm/core/child_process.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "temp_dir.hpp"

using mrm::core::ChildProcess;
using mrm::core::IoStatus;

namespace {

std::string read_all(ChildProcess& c, double seconds = 5.0) {
  std::string out;
  char buf[256];
  for (;;) {
    std::size_t got = 0;
    const IoStatus s = c.exchange(nullptr, 0, buf, sizeof buf, ChildProcess::deadline_in(seconds), nullptr, &got);
    out.append(buf, got);
    if (s != IoStatus::ok) return out;
  }
}

bool process_exists(pid_t pid) { return kill(pid, 0) == 0; }

}  // namespace

TEST(ChildProcess, TalksThroughPipesBothWaysAtOnce) {
  ChildProcess cat({"cat"});
  // More than a pipe holds (64 KiB), written and read at once: a plain write-then-read would
  // block on the full pipes.
  std::string data(1 << 20, 'x');
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<char>('a' + i % 26);
  std::string back(data.size(), '\0');
  ASSERT_EQ(cat.exchange(data.data(), data.size(), back.data(), back.size(), ChildProcess::deadline_in(20.0)),
            IoStatus::ok);
  EXPECT_EQ(back, data);
  cat.close_stdin();
  const ChildProcess::Exit e = cat.wait(ChildProcess::deadline_in(5.0));
  EXPECT_TRUE(e.exited);
  EXPECT_EQ(e.code, 0);
}

TEST(ChildProcess, NoShellAndACleanEnvironment) {
  // Arguments reach the program as they are: no splitting, no globbing, no variables.
  ChildProcess echo({"printf", "%s|", "a b", "*", "$HOME", ";", "x"});
  EXPECT_EQ(read_all(echo), "a b|*|$HOME|;|x|");
  setenv("MRM_CHILD_TEST_SECRET", "leaked", 1);
  mrm::core::ChildOptions only;
  only.environment = {"ONLY=this"};
  ChildProcess env({"env"}, only);
  EXPECT_EQ(read_all(env), "ONLY=this\n");
  ChildProcess defaults({"env"});
  const std::string d = read_all(defaults);
  EXPECT_EQ(d.find("MRM_CHILD_TEST_SECRET"), std::string::npos) << d;
  EXPECT_NE(d.find("LC_ALL=C\n"), std::string::npos) << d;
  EXPECT_NE(d.find("PATH="), std::string::npos) << d;
  unsetenv("MRM_CHILD_TEST_SECRET");
}

TEST(ChildProcess, OnlyItsOwnDescriptorsSignalsAtTheirDefaults) {
  const int leaked = open("/dev/null", O_RDONLY);  // not close-on-exec
  ASSERT_GE(leaked, 3);
  signal(SIGUSR1, SIG_IGN);  // an ignored signal survives exec unless reset
  ChildProcess sleeper({"sleep", "5"});
  const std::string fd_dir = "/proc/" + std::to_string(sleeper.pid()) + "/fd";
  // Wait until it sleeps: past the exec and past the dynamic loader's own open files (it holds
  // the libraries it maps open while it starts).
  std::string fds;
  for (int i = 0; i < 500; ++i) {
    std::ifstream stat("/proc/" + std::to_string(sleeper.pid()) + "/stat");
    std::string content((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    if (content.find("(sleep) S ") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (int fd = 0; fd < 64; ++fd)
    if (access((fd_dir + "/" + std::to_string(fd)).c_str(), F_OK) == 0) fds += std::to_string(fd) + " ";
  EXPECT_EQ(fds, "0 1 2 ");
  std::ifstream status("/proc/" + std::to_string(sleeper.pid()) + "/status");
  std::string line, ignored;
  while (std::getline(status, line))
    if (line.rfind("SigIgn:", 0) == 0) ignored = line;
  EXPECT_EQ(ignored, "SigIgn:\t0000000000000000");
  close(leaked);
  signal(SIGUSR1, SIG_DFL);
}

TEST(ChildProcess, AProgramThatCannotStartIsAnErrorNamingIt) {
  try {
    mrm::core::ChildOptions named;
    named.name = "the emulator";
    ChildProcess c({"mrm-no-such-program-xyz"}, named);
    FAIL() << "started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the emulator: cannot start mrm-no-such-program-xyz: not found"),
              std::string::npos)
        << e.what();
  }
  mrm::test_support::TempDir dir("child_process");
  const std::string plain = (dir.path() / "not_executable").string();
  std::ofstream(plain) << "#!/bin/sh\n";
  chmod(plain.c_str(), 0644);
  try {
    ChildProcess c({plain});
    FAIL() << "started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
  }
}

TEST(ChildProcess, AHungChildIsATimeoutNotAHang) {
  const auto start = std::chrono::steady_clock::now();
  pid_t pid;
  {
    ChildProcess sleeper({"sleep", "30"});
    pid = sleeper.pid();
    char c;
    EXPECT_EQ(sleeper.read_exact(&c, 1, ChildProcess::deadline_in(0.2)), IoStatus::timeout);
    const ChildProcess::Exit e = sleeper.wait(ChildProcess::deadline_in(0.1));  // kills it at the deadline
    EXPECT_TRUE(e.exited);
    EXPECT_EQ(e.signal, SIGKILL);
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  EXPECT_FALSE(process_exists(pid));
  {
    ChildProcess sleeper({"sleep", "30"});
    pid = sleeper.pid();
  }  // the destructor kills and reaps it
  EXPECT_FALSE(process_exists(pid));
}

TEST(ChildProcess, ExitsAreReportedAndWritingToThemIsNoSigpipe) {
  ChildProcess three({"sh", "-c", "echo oops >&2; exit 3"});
  char c;
  EXPECT_EQ(three.read_exact(&c, 1, ChildProcess::deadline_in(5.0)), IoStatus::closed);
  const ChildProcess::Exit e = three.wait(ChildProcess::deadline_in(5.0));
  EXPECT_EQ(e.code, 3);
  EXPECT_EQ(ChildProcess::describe(e), "exit status 3");
  EXPECT_EQ(three.stderr_tail(), "oops\n");
  const std::string big(1 << 17, 'z');
  EXPECT_EQ(three.write_all(big.data(), big.size(), ChildProcess::deadline_in(5.0)), IoStatus::closed);
  ChildProcess killed({"sh", "-c", "kill -9 $$"});
  EXPECT_EQ(killed.wait(ChildProcess::deadline_in(5.0)).signal, SIGKILL);
  EXPECT_EQ(ChildProcess::describe(killed.wait(ChildProcess::deadline_in(1.0))), "killed by signal 9 (Killed)");
}

TEST(ChildProcess, DiesWithItsParentAlsoUnderSigkill) {
  for (int sig : {SIGKILL, SIGTERM}) {
    int pipe_fds[2];
    ASSERT_EQ(pipe(pipe_fds), 0);
    const pid_t parent = fork();
    ASSERT_GE(parent, 0);
    if (parent == 0) {  // the parent of the child under test
      close(pipe_fds[0]);
      try {
        ChildProcess sleeper({"sleep", "60"});
        const pid_t pid = sleeper.pid();
        if (write(pipe_fds[1], &pid, sizeof pid) != sizeof pid) _exit(1);
        pause();  // until killed
      } catch (...) {
      }
      _exit(1);
    }
    close(pipe_fds[1]);
    pid_t grandchild = -1;
    ASSERT_EQ(read(pipe_fds[0], &grandchild, sizeof grandchild), static_cast<ssize_t>(sizeof grandchild));
    close(pipe_fds[0]);
    ASSERT_TRUE(process_exists(grandchild));
    kill(parent, sig);
    waitpid(parent, nullptr, 0);
    bool gone = false;
    for (int i = 0; i < 500 && !gone; ++i) {
      // The child is reparented (to init or a subreaper) and reaped there; until then a zombie.
      std::ifstream st("/proc/" + std::to_string(grandchild) + "/stat");
      std::string content((std::istreambuf_iterator<char>(st)), std::istreambuf_iterator<char>());
      gone = content.empty() || content.find(") Z ") != std::string::npos;
      if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(gone) << "the child outlived its parent killed by signal " << sig;
  }
}
