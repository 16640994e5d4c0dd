#include "mrm/core/no_follow.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace mrm::core {

namespace {

std::string shown_or(const std::string& shown, const std::string& path) { return shown.empty() ? path : shown; }

// "DIR" and "NAME" of "DIR/NAME" ("." for a bare name).
void split(const std::string& path, std::string& dir, std::string& name) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) {
    dir = ".";
    name = path;
  } else {
    dir = slash == 0 ? "/" : path.substr(0, slash);
    name = path.substr(slash + 1);
  }
}

[[noreturn]] void fail(const char* verb, const std::string& shown, const std::string& reason) {
  throw std::runtime_error(std::string("cannot ") + verb + " " + shown + ": " + reason);
}

// The directory of `path`, opened without following a link at its last component.
UniqueFd open_parent(const std::string& path, std::string& name, const char* verb, const std::string& shown) {
  std::string dir;
  split(path, dir, name);
  if (name.empty() || name == "." || name == "..") fail(verb, shown, "not a file name");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    struct stat st {};
    if ((e == ELOOP || e == ENOTDIR) && ::lstat(dir.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
      fail(verb, shown, "its directory " + dir + " is a symbolic link (not followed)");
    fail(verb, shown, std::strerror(e));
  }
  return UniqueFd(fd);
}

std::string link_reason(int parent, const std::string& name, int e) {
  struct stat st {};
  if ((e == ELOOP || e == EEXIST) && ::fstatat(parent, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 &&
      S_ISLNK(st.st_mode))
    return "it is a symbolic link (not followed)";
  return std::strerror(e);
}

}  // namespace

UniqueFd::~UniqueFd() {
  if (fd_ >= 0) ::close(fd_);
}

UniqueFd& UniqueFd::operator=(UniqueFd&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.release();
  }
  return *this;
}

UniqueFd open_for_writing(const std::string& path, WriteMode mode, const std::string& shown_as) {
  const std::string shown = shown_or(shown_as, path);
  std::string name;
  const UniqueFd parent = open_parent(path, name, "write", shown);
  int flags = O_WRONLY | O_NOFOLLOW | O_CLOEXEC;
  switch (mode) {
    case WriteMode::truncate:
      flags |= O_CREAT | O_TRUNC;
      break;
    case WriteMode::append:
      flags |= O_APPEND;
      break;
    case WriteMode::create_new:
      flags |= O_CREAT | O_EXCL;
      break;
  }
  int fd;
  do {
    fd = ::openat(parent.get(), name.c_str(), flags, 0666);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) fail("write", shown, link_reason(parent.get(), name, errno));
  struct stat st {};
  // A regular file, or a device such as /dev/null (a caller's choice of path, e.g. a test's sink).
  if (::fstat(fd, &st) != 0 || !(S_ISREG(st.st_mode) || S_ISCHR(st.st_mode))) {
    ::close(fd);
    fail("write", shown, "not a regular file");
  }
  return UniqueFd(fd);
}

std::FILE* fopen_for_writing(const std::string& path, WriteMode mode, const std::string& shown) {
  UniqueFd fd = open_for_writing(path, mode, shown);
  std::FILE* f = ::fdopen(fd.get(), mode == WriteMode::append ? "ab" : "wb");
  if (!f) fail("write", shown_or(shown, path), std::strerror(errno));
  fd.release();
  return f;
}

void write_file(const std::string& path, const std::string& text, WriteMode mode, const std::string& shown) {
  UniqueFd fd = open_for_writing(path, mode, shown);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd.get(), text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write", shown_or(shown, path), std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd.release()) != 0) fail("write", shown_or(shown, path), std::strerror(errno));
}

bool read_file(const std::string& path, std::string& text, const std::string& shown_as) {
  const std::string shown = shown_or(shown_as, path);
  std::string name;
  UniqueFd parent;
  try {
    parent = open_parent(path, name, "read", shown);
  } catch (const std::runtime_error&) {
    struct stat st {};
    std::string dir;
    split(path, dir, name);
    if (::lstat(dir.c_str(), &st) != 0 && errno == ENOENT) return false;
    throw;
  }
  const int raw = ::openat(parent.get(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (raw < 0) {
    if (errno == ENOENT) return false;
    fail("read", shown, link_reason(parent.get(), name, errno));
  }
  const UniqueFd fd(raw);
  text.clear();
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("read", shown, std::strerror(errno));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  return true;
}

bool own_directory(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return false;
    throw std::runtime_error("cannot use " + path + ": " + std::strerror(errno));
  }
  if (S_ISLNK(st.st_mode))
    throw std::runtime_error("cannot use " + path + ": it is a symbolic link, not the directory an earlier run made");
  if (!S_ISDIR(st.st_mode)) throw std::runtime_error("cannot use " + path + ": it is not a directory");
  if (st.st_uid != ::geteuid())
    throw std::runtime_error("cannot use " + path + ": it is owned by user " + std::to_string(st.st_uid) +
                             ", not by this user (" + std::to_string(::geteuid()) + ")");
  return true;
}

void make_own_directory(const std::string& path) {
  if (own_directory(path)) return;
  if (::mkdir(path.c_str(), 0700) != 0 && errno != EEXIST)
    throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  own_directory(path);  // again: something may have appeared meanwhile
}

}  // namespace mrm::core
