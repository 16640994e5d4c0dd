#include "progress.hpp"
#include <cmath>

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>
#include <utility>

namespace mrm::app {
namespace {
constexpr double kTtyInterval = 0.2;  // s between redraws of the bar
constexpr double kLogInterval = 5.0;  // s between lines when stderr is not a terminal
constexpr int kBarWidth = 30;

std::string clock_text(double s) {
  if (!(s >= 0.0) || s > 1e7) return "--:--";
  const long t = std::lround(s);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60)
                   : fmt::format("{:02}:{:02}", t / 60, t % 60);
}
}  // namespace

Progress::Progress(long total, long already, std::string who, std::string unit)
    : total_(total),
      done_(already),
      already_(already),
      who_(std::move(who)),
      unit_(std::move(unit)),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::episode_done() { set_done(done_ + 1); }

void Progress::set_done(long done) {
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < (tty_ ? kTtyInterval : kLogInterval)) return;
  last_ = now;
  print(false);
}

void Progress::finish() { print(true); }

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::print(bool final_line) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const long fresh = done_ - already_;
  const double rate = elapsed > 0.0 ? static_cast<double>(fresh) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : -1.0;
  const std::string counts = fmt::format("{}/{} {}, {:.2f}/s, elapsed {}, ETA {}", done_, total_, unit_, rate,
                                         clock_text(elapsed), clock_text(final_line ? 0.0 : eta));
  if (tty_) {
    const int filled = total_ > 0 ? static_cast<int>(kBarWidth * done_ / total_) : kBarWidth;
    fmt::print(stderr, "\r[{}{}] {}\x1b[K{}", std::string(static_cast<std::size_t>(filled), '#'),
               std::string(static_cast<std::size_t>(kBarWidth - filled), '.'), counts, final_line ? "\n" : "");
  } else {
    fmt::print(stderr, "{}: {}\n", who_, counts);
  }
  std::fflush(stderr);
}

}  // namespace mrm::app
