// One run in a child process (campaign --isolate): a controller from outside the library (a
// plugin) that crashes takes its own process down, not the campaign. The child is a fork of
// this process (no exec: the scenario, the loaded plugin and the compiled model are already in
// memory), runs the scenario on its one thread and writes the packed metrics row (the journal's
// form, episode_metrics.hpp) into a pipe; the parent reads it and reaps the child.
//
// The fork is made from a process with one thread (run_campaign_job refuses --isolate with more
// than one worker, the CLI refuses it under MPI): a lock that another thread held at the fork (in
// malloc, in ASan's allocator, in a registry) would stay locked in the child forever. Measured:
// with 2 workers under ASan a child hung on such a futex. The child runs the simulation and
// leaves with _exit().
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrm/campaign/campaign.hpp"

namespace mrm {
namespace {

constexpr int kChildThrew = 3;  // exit status: the run threw; the pipe holds the message

bool write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

std::string read_all(int fd) {
  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    out.append(buf, static_cast<std::size_t>(r));
  }
  return out;
}

[[noreturn]] void child(const Scenario& scenario, int fd) {
  try {
    const EpisodeMetrics m = run_metrics(scenario);
    std::vector<double> packed(packed_metric_size(m.dof()));
    pack_metrics(m, packed.data());
    const bool ok = write_all(fd, reinterpret_cast<const char*>(packed.data()), packed.size() * sizeof(double));
    ::_exit(ok ? 0 : 1);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    write_all(fd, what.data(), what.size());
  } catch (...) {
    const std::string what = "an exception that is not a std::exception";
    write_all(fd, what.data(), what.size());
  }
  ::_exit(kChildThrew);
}

EpisodeMetrics crashed(int dof) {
  EpisodeMetrics m;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  JointStats js;
  js.rmse = js.max_abs_error = js.max_abs_tau = js.saturated_fraction = js.u_total_variation = nan;
  js.control_effort = nan;
  m.joints.assign(static_cast<std::size_t>(dof), js);
  m.rmse_total = nan;
  m.diverged = true;
  m.diverged_at = nan;
  m.diverged_cause = DivergenceCause::controller_crashed;
  return m;
}

}  // namespace

EpisodeMetrics run_metrics_isolated(const Scenario& scenario, const std::string& what) {
  const int dof = scenario.model.dof();
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(fmt::format("pipe: {}", std::strerror(errno)));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(fmt::format("fork: {}", std::strerror(err)));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(scenario, fds[1]);
  }
  ::close(fds[1]);
  const std::string bytes = read_all(fds[0]);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kChildThrew) throw std::runtime_error(bytes);
  const std::size_t want = packed_metric_size(dof) * sizeof(double);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && bytes.size() == want) {
    std::vector<double> packed(packed_metric_size(dof));
    std::memcpy(packed.data(), bytes.data(), want);
    EpisodeMetrics m;
    if (unpack_metrics(packed.data(), dof, m)) return m;
  }
  const std::string how = WIFSIGNALED(status)
                              ? fmt::format("died of signal {} ({})", WTERMSIG(status), ::strsignal(WTERMSIG(status)))
                              : fmt::format("exited with status {} and {} of {} bytes of its row",
                                            WIFEXITED(status) ? WEXITSTATUS(status) : -1, bytes.size(), want);
  std::fprintf(stderr, "campaign --isolate: %s %s: its row is diverged (controller_crashed)\n", what.c_str(),
               how.c_str());
  return crashed(dof);
}

}  // namespace mrm
