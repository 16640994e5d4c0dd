#pragma once
// Files the program creates or appends to, opened without following symbolic links, so that a
// link planted where an output, a journal or a temporary file will be (by another user, or left
// by accident) makes the write fail with a message naming it instead of overwriting the file the
// link points to (issue 18; docs/security.md).
//
// How: the file's directory is opened with O_DIRECTORY | O_NOFOLLOW (its last component may not
// be a link), the file with openat() relative to that descriptor and O_NOFOLLOW | O_CLOEXEC (and
// O_EXCL for a file that must be new). Earlier components of the path (e.g. a /home that is a
// link) are followed as usual: they are the user's choice, not a name the program made up.
// A directory the program reuses from an earlier run (a campaign's state directory, for
// --resume) must be a real directory owned by the user: own_directory() checks it with lstat.
#include <cstdio>
#include <string>

namespace mrm::core {

// A file descriptor, closed at destruction.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) noexcept : fd_(fd) {}
  ~UniqueFd();
  UniqueFd(UniqueFd&& o) noexcept : fd_(o.release()) {}
  UniqueFd& operator=(UniqueFd&& o) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  int get() const noexcept { return fd_; }
  int release() noexcept {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  explicit operator bool() const noexcept { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

enum class WriteMode {
  truncate,    // create or truncate (O_CREAT | O_TRUNC)
  append,      // an existing file, appended to (O_APPEND; not created)
  create_new,  // a file that must not exist yet (O_CREAT | O_EXCL): temporaries
};

// Opens `path` for writing as described above. Throws std::runtime_error "cannot write SHOWN:
// REASON" (SHOWN: the name for messages, default `path`); a link at the file or at its directory
// gives the reason "... is a symbolic link (not followed)".
UniqueFd open_for_writing(const std::string& path, WriteMode mode, const std::string& shown = "");
// The same as a stdio stream ("wb" or "ab"), owned by the caller (std::fclose).
std::FILE* fopen_for_writing(const std::string& path, WriteMode mode, const std::string& shown = "");
// Writes `text` to `path` (open_for_writing, then every byte, then close); throws as it does.
void write_file(const std::string& path, const std::string& text, WriteMode mode, const std::string& shown = "");
// Reads a whole file without following a link at it (O_NOFOLLOW). False when it does not exist;
// throws std::runtime_error "cannot read SHOWN: REASON" on other failures.
bool read_file(const std::string& path, std::string& text, const std::string& shown = "");

// A directory of the program's from an earlier run, checked before it is used: false when
// nothing is at `path`; true when it is a real directory (lstat: not a symbolic link) owned by
// this user (geteuid()); otherwise throws std::runtime_error naming `path` and what it is.
bool own_directory(const std::string& path);
// own_directory(), creating the directory (mode 0700) when nothing is there.
void make_own_directory(const std::string& path);

}  // namespace mrm::core
