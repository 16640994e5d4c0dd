#include "mrm/core/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace mrm::core {

namespace {

// The program's path: argv0 itself when it holds a '/', else the first executable on PATH.
std::string resolve(const std::string& argv0) {
  if (argv0.find('/') != std::string::npos) return argv0;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    std::string candidate = dir + "/" + argv0;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

void set_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

int remaining_ms(ChildProcess::Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - ChildProcess::Clock::now());
  return left.count() <= 0 ? 0 : static_cast<int>(std::min<long long>(left.count() + 1, 1 << 30));
}

// In the child: tells the parent errno through the report pipe and exits.
[[noreturn]] void report_and_exit(int report) {
  const int e = errno;
  ssize_t ignored = write(report, &e, sizeof e);
  (void)ignored;
  _exit(127);
}

// In the child between fork and exec: only async-signal-safe calls.
[[noreturn]] void exec_child(pid_t parent, int in, int out, int err, int report, const char* path, char* const* argv,
                             char* const* envp, const char* cwd) {
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) report_and_exit(report);
  if (getppid() != parent) _exit(127);  // the parent died before the death signal was armed
  if (dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0) report_and_exit(report);
  if (report != 3) {
    if (dup2(report, 3) < 0) report_and_exit(report);
    report = 3;
  }
  fcntl(3, F_SETFD, FD_CLOEXEC);
  // Nothing else of the parent's: close 4.. (the report pipe stays, close-on-exec).
  if (syscall(SYS_close_range, 4u, ~0u, 0u) != 0) {
    for (int fd = 4; fd < 65536; ++fd) close(fd);
  }
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int s = 1; s < NSIG; ++s) signal(s, SIG_DFL);  // SIG_IGN would survive exec
  if (cwd && *cwd && chdir(cwd) != 0) report_and_exit(report);
  execve(path, argv, envp);
  report_and_exit(report);
}

}  // namespace

const char* to_string(IoStatus s) noexcept {
  switch (s) {
    case IoStatus::ok:
      return "ok";
    case IoStatus::closed:
      return "closed";
    case IoStatus::timeout:
      return "timeout";
  }
  return "unknown";
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options)
    : name_(options.name.empty() && !argv.empty() ? argv[0] : options.name) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: empty argument vector");
  const std::string path = resolve(argv[0]);
  if (path.empty()) throw std::runtime_error(name_ + ": cannot start " + argv[0] + ": not found on PATH");
  std::vector<std::string> env = options.environment;
  if (env.empty()) {
    const char* p = std::getenv("PATH");
    env = {std::string("PATH=") + (p ? p : "/usr/local/bin:/usr/bin:/bin"), "LC_ALL=C"};
  }
  // Everything the child needs, prepared before fork (no allocation after it).
  std::vector<std::string> args = argv;
  std::vector<char*> c_argv, c_env;
  for (std::string& a : args) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  for (std::string& e : env) c_env.push_back(e.data());
  c_env.push_back(nullptr);

  signal(SIGPIPE, SIG_IGN);  // a child that exits must give EPIPE, not kill the parent
  int in[2], out[2], err[2], report[2];
  if (pipe2(in, O_CLOEXEC) != 0) throw std::runtime_error(name_ + ": pipe: " + std::strerror(errno));
  if (pipe2(out, O_CLOEXEC) != 0) {
    close(in[0]), close(in[1]);
    throw std::runtime_error(name_ + ": pipe: " + std::strerror(errno));
  }
  if (pipe2(err, O_CLOEXEC) != 0) {
    close(in[0]), close(in[1]), close(out[0]), close(out[1]);
    throw std::runtime_error(name_ + ": pipe: " + std::strerror(errno));
  }
  if (pipe2(report, O_CLOEXEC) != 0) {
    for (int fd : {in[0], in[1], out[0], out[1], err[0], err[1]}) close(fd);
    throw std::runtime_error(name_ + ": pipe: " + std::strerror(errno));
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    const int e = errno;
    for (int fd : {in[0], in[1], out[0], out[1], err[0], err[1], report[0], report[1]}) close(fd);
    throw std::runtime_error(name_ + ": fork: " + std::strerror(e));
  }
  if (pid == 0)
    exec_child(parent, in[0], out[1], err[1], report[1], path.c_str(), c_argv.data(), c_env.data(),
               options.working_directory.c_str());
  pid_ = pid;
  close(in[0]);
  close(out[1]);
  close(err[1]);
  close(report[1]);
  stdin_fd_ = in[1];
  stdout_fd_ = out[0];
  stderr_fd_ = err[0];
  set_nonblocking(stdin_fd_);
  set_nonblocking(stdout_fd_);
  set_nonblocking(stderr_fd_);
  // The exec's outcome: the report pipe closes on a successful exec, or carries errno.
  int child_errno = 0;
  ssize_t n;
  do {
    n = read(report[0], &child_errno, sizeof child_errno);
  } while (n < 0 && errno == EINTR);
  close(report[0]);
  if (n == static_cast<ssize_t>(sizeof child_errno)) {
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    close_all();
    throw std::runtime_error(name_ + ": cannot start " + path + ": " + std::strerror(child_errno));
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !exit_.exited) kill();
  close_all();
}

void ChildProcess::close_all() noexcept {
  for (int* fd : {&stdin_fd_, &stdout_fd_, &stderr_fd_})
    if (*fd >= 0) {
      close(*fd);
      *fd = -1;
    }
}

void ChildProcess::close_stdin() noexcept {
  if (stdin_fd_ >= 0) {
    close(stdin_fd_);
    stdin_fd_ = -1;
  }
}

void ChildProcess::drain_stderr() noexcept {
  if (stderr_fd_ < 0) return;
  char buf[1024];
  for (;;) {
    const ssize_t n = read(stderr_fd_, buf, sizeof buf);
    if (n > 0) {
      try {
        stderr_.append(buf, static_cast<std::size_t>(n));
        if (stderr_.size() > 2 * kStderrKeep) stderr_.erase(0, stderr_.size() - kStderrKeep);
      } catch (...) {
      }
      continue;
    }
    if (n == 0) {  // the child closed it
      close(stderr_fd_);
      stderr_fd_ = -1;
    }
    return;  // EAGAIN or an error
  }
}

std::string ChildProcess::stderr_tail() {
  drain_stderr();
  return stderr_.size() > kStderrKeep ? stderr_.substr(stderr_.size() - kStderrKeep) : stderr_;
}

IoStatus ChildProcess::write_all(const void* data, std::size_t n, Clock::time_point deadline) {
  return exchange(data, n, nullptr, 0, deadline);
}

IoStatus ChildProcess::read_exact(void* data, std::size_t n, Clock::time_point deadline) {
  return exchange(nullptr, 0, data, n, deadline);
}

IoStatus ChildProcess::exchange(const void* out, std::size_t n_out, void* in, std::size_t n_in,
                                Clock::time_point deadline, std::size_t* written, std::size_t* read_count) {
  const char* o = static_cast<const char*>(out);
  char* i = static_cast<char*>(in);
  std::size_t done_out = 0, done_in = 0;
  IoStatus status = IoStatus::ok;
  for (;;) {
    // Try first without waiting (the common case: the pipe has room, the answer is there).
    while (done_out < n_out && stdin_fd_ >= 0) {
      const ssize_t w = write(stdin_fd_, o + done_out, n_out - done_out);
      if (w > 0) {
        done_out += static_cast<std::size_t>(w);
        continue;
      }
      if (w < 0 && errno == EINTR) continue;
      if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
      status = IoStatus::closed;  // EPIPE: the child's end is closed
      break;
    }
    if (done_out < n_out && stdin_fd_ < 0) status = IoStatus::closed;
    while (done_in < n_in) {
      const ssize_t r = read(stdout_fd_, i + done_in, n_in - done_in);
      if (r > 0) {
        done_in += static_cast<std::size_t>(r);
        continue;
      }
      if (r < 0 && errno == EINTR) continue;
      if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
      status = IoStatus::closed;  // end of file (or an error): the child closed its stdout
      break;
    }
    if (status != IoStatus::ok) break;
    if (done_out == n_out && done_in == n_in) break;
    pollfd fds[3];
    int count = 0;
    if (done_out < n_out) fds[count++] = {stdin_fd_, POLLOUT, 0};
    if (done_in < n_in) fds[count++] = {stdout_fd_, POLLIN, 0};
    if (stderr_fd_ >= 0) fds[count++] = {stderr_fd_, POLLIN, 0};  // a child blocked on stderr must not hang us
    const int ready = poll(fds, static_cast<nfds_t>(count), remaining_ms(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) {
      status = IoStatus::closed;
      break;
    }
    drain_stderr();
    if (ready == 0 && Clock::now() >= deadline) {
      status = IoStatus::timeout;
      break;
    }
  }
  if (written) *written = done_out;
  if (read_count) *read_count = done_in;
  return status;
}

ChildProcess::Exit ChildProcess::try_wait() {
  if (pid_ <= 0 || exit_.exited) return exit_;
  int st = 0;
  const pid_t r = waitpid(pid_, &st, WNOHANG);
  if (r == pid_) {
    exit_.exited = true;
    if (WIFEXITED(st)) exit_.code = WEXITSTATUS(st);
    if (WIFSIGNALED(st)) exit_.signal = WTERMSIG(st);
  }
  return exit_;
}

ChildProcess::Exit ChildProcess::wait(Clock::time_point deadline) {
  for (;;) {
    const Exit e = try_wait();
    if (e.exited || pid_ <= 0) return e;
    if (Clock::now() >= deadline) return kill();
    drain_stderr();
    usleep(1000);
  }
}

ChildProcess::Exit ChildProcess::finish(Clock::time_point deadline) {
  close_stdin();
  char buf[4096];
  for (;;) {
    std::size_t got = 0;
    const IoStatus s = exchange(nullptr, 0, buf, sizeof buf, deadline, nullptr, &got);
    if (s == IoStatus::ok) continue;  // a full buffer: there may be more
    if (s == IoStatus::timeout) return kill();
    break;  // closed: the child closed its stdout (it exited, or is about to)
  }
  return wait(deadline);
}

ChildProcess::Exit ChildProcess::kill() {
  if (pid_ <= 0 || exit_.exited) return exit_;
  ::kill(pid_, SIGKILL);
  int st = 0;
  while (waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
  }
  exit_.exited = true;
  if (WIFEXITED(st)) exit_.code = WEXITSTATUS(st);
  if (WIFSIGNALED(st)) exit_.signal = WTERMSIG(st);
  drain_stderr();
  return exit_;
}

std::string ChildProcess::describe(const Exit& e) {
  if (!e.exited) return "running";
  if (e.signal != 0) return "killed by signal " + std::to_string(e.signal) + " (" + strsignal(e.signal) + ")";
  return "exit status " + std::to_string(e.code);
}

}  // namespace mrm::core
