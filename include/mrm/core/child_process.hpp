#pragma once
// A child process the program talks to through pipes: started from an argument vector (never
// through a shell), with a cleaned environment, dying with its parent, and read with deadlines,
// so that a child that hangs is an error naming it, never a hang of the parent.
//
// The one way the library starts a program (no std::system, no popen anywhere: a ctest greps
// src/, app/ and python/src/ for them): the joint modules' emulators (src/pil) and the figure
// scripts (src/output/figure_script.cpp).
//
//   ChildProcess qemu({"qemu-system-arm", "-M", "mps2-an386", ...}, {.name = "joint 2's emulator"});
//   qemu.write_all(frame, sizeof frame, ChildProcess::deadline_in(2.0));
//   if (qemu.read_exact(&reply, sizeof reply, ChildProcess::deadline_in(2.0)) != IoStatus::ok) ...
//
// Guarantees (tests/test_child_process.cpp):
//  - the program is found on the parent's PATH (or given with a '/'), executed with execve: no
//    shell, so no word splitting, globbing or quoting of arguments;
//  - the environment is exactly ChildOptions::environment (default: PATH and LC_ALL=C);
//  - only the child's stdin, stdout and stderr are open in it (no other descriptor of the parent
//    leaks), its signal mask is empty and its signal dispositions are the defaults;
//  - it dies with the parent: PR_SET_PDEATHSIG (SIGKILL), also when the parent is killed with
//    SIGKILL. The death signal follows the *thread* that started the child: start children from
//    a thread that lives as long as they should (the main thread, in mrm-ftc);
//  - the destructor kills (SIGKILL) and reaps a child that is still running;
//  - a program that cannot be executed (not found, not executable) is reported by start as a
//    std::runtime_error naming it and the reason, not as a child that exits 127;
//  - writing to a child that exited gives IoStatus::closed, not SIGPIPE: starting a child sets
//    SIGPIPE to ignored in the parent (process-wide; a program that relies on SIGPIPE should
//    not use this helper).
//
// Its stderr is kept in a bounded buffer (the last kStderrKeep bytes; drained whenever the
// helper waits) for error messages: stderr_tail().
#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace mrm::core {

struct ChildOptions {
  std::string name;                      // for messages ("joint 2's emulator"); default: argv[0]
  std::vector<std::string> environment;  // "NAME=value" each; empty: PATH=<the parent's PATH>, LC_ALL=C
  std::string working_directory;         // empty: the parent's
};

enum class IoStatus : int {
  ok,       // all the bytes
  closed,   // the child closed its end (it exited or closed the descriptor); fewer bytes
  timeout,  // the deadline passed; fewer bytes
};

const char* to_string(IoStatus s) noexcept;

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kStderrKeep = 4096;

  // Starts argv[0] with the arguments argv[1..]. Throws std::runtime_error (naming the program
  // and why) when it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options = {});
  ~ChildProcess();  // kills (SIGKILL) and reaps the child if it still runs
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  static Clock::time_point deadline_in(double seconds) {
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }

  const std::string& name() const noexcept { return name_; }
  pid_t pid() const noexcept { return pid_; }

  // Writes all n bytes to the child's stdin before the deadline.
  IoStatus write_all(const void* data, std::size_t n, Clock::time_point deadline);
  // Reads exactly n bytes from the child's stdout before the deadline.
  IoStatus read_exact(void* data, std::size_t n, Clock::time_point deadline);
  // Both at once: writes n_out bytes to stdin while reading n_in bytes from stdout (a child that
  // answers while it reads, e.g. a filter, cannot block the two on full pipes). `written` and
  // `read` (may be null) say how far each got.
  IoStatus exchange(const void* out, std::size_t n_out, void* in, std::size_t n_in, Clock::time_point deadline,
                    std::size_t* written = nullptr, std::size_t* read = nullptr);
  // Closes the child's stdin (it sees the end of its input).
  void close_stdin() noexcept;

  // The child's exit: whether it has exited, its exit code or the signal that ended it.
  struct Exit {
    bool exited = false;  // false: still running (try_wait) or not reaped
    int code = -1;        // exit status, when it exited normally
    int signal = 0;       // the signal that ended it, else 0
  };
  // Reaps the child if it has exited (does not block).
  Exit try_wait();
  // Waits until the deadline for the child to exit; then kills it (SIGKILL) and reaps it.
  Exit wait(Clock::time_point deadline);
  // Kills it now (SIGKILL) and reaps it.
  Exit kill();
  // For a child that is only run (a script): closes its stdin, reads and discards its stdout
  // until it closes it (its stderr kept as always), then waits for its exit; at the deadline it
  // is killed (SIGKILL) and reaped.
  Exit finish(Clock::time_point deadline);
  // "exit status 3", "killed by signal 9 (Killed)", "running".
  static std::string describe(const Exit& e);

  // The last bytes (at most kStderrKeep) the child wrote to its stderr so far.
  std::string stderr_tail();

 private:
  void drain_stderr() noexcept;
  void close_all() noexcept;

  std::string name_;
  pid_t pid_ = -1;
  int stdin_fd_ = -1, stdout_fd_ = -1, stderr_fd_ = -1;
  std::string stderr_;
  Exit exit_;
};

}  // namespace mrm::core
