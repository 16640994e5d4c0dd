#include "mrm/core/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace mrm::core {

namespace {

std::string holder_of(int fd) {
  char buf[1024];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "another process";
  std::string s(buf, static_cast<std::size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == '\0')) s.pop_back();
  return s.empty() ? "another process" : s;
}

}  // namespace

std::string RunLock::own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string out;
  std::size_t start = 0;
  bool first = true;
  while (start < raw.size()) {
    std::size_t end = raw.find('\0', start);
    if (end == std::string::npos) end = raw.size();
    std::string arg = raw.substr(start, end - start);
    if (first) {
      const std::size_t slash = arg.find_last_of('/');
      if (slash != std::string::npos) arg = arg.substr(slash + 1);
      first = false;
    } else {
      out += ' ';
    }
    for (char& c : arg)
      if (c == '\n' || c == '\r') c = ' ';
    out += arg;
    start = end + 1;
  }
  if (out.size() > 300) out = out.substr(0, 300) + "...";
  return out.empty() ? "unknown command" : out;
}

RunLock::RunLock(std::string lock_path) : path_(std::move(lock_path)) {
  for (int attempt = 0;; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int e = errno;
      throw std::runtime_error("cannot lock the output directory: " + path_ + ": " +
                               (e == ELOOP ? std::string("it is a symbolic link (not followed)") : std::strerror(e)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      if (e == EWOULDBLOCK) {
        // The holder writes its name just after it locks: give it a moment.
        std::string holder = holder_of(fd);
        for (int i = 0; i < 50 && holder == "another process"; ++i) {
          ::usleep(2000);
          holder = holder_of(fd);
        }
        ::close(fd);
        throw Busy{holder};
      }
      ::close(fd);
      throw std::runtime_error("cannot lock the output directory: " + path_ + ": " + std::strerror(e));
    }
    // Still the file at the path? (A holder that finished removed it after we opened it.)
    struct stat by_fd {
    }, by_path{};
    if (::fstat(fd, &by_fd) == 0 && ::lstat(path_.c_str(), &by_path) == 0 && by_fd.st_dev == by_path.st_dev &&
        by_fd.st_ino == by_path.st_ino) {
      fd_ = fd;
      break;
    }
    ::close(fd);
    if (attempt > 100) throw std::runtime_error("cannot lock the output directory: " + path_ + ": it keeps changing");
  }
  const std::string text = "pid " + std::to_string(::getpid()) + " (" + own_command_line() + ")\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    // The lock holds all the same; only the refused run's message is poorer.
  }
}

RunLock::~RunLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while locked: a run that opened it meanwhile sees the inode gone
  ::close(fd_);
}

}  // namespace mrm::core
