#pragma once
// One writer per output directory: every command that writes an --out DIR (simulate, campaign,
// tune, reproduce, pil, replay; through OutputTransaction) holds an exclusive lock on
// PARENT/.BASE.mrm-lock (BASE = DIR's last component) from before it looks at DIR until its
// staging directory (and a campaign's state directory) is cleaned up. A second run on the same
// DIR is refused at once, naming the holder, instead of replacing the first one's table and
// deleting its journal.
//
// How: flock(LOCK_EX | LOCK_NB) on the lock file (opened O_NOFOLLOW); the holder writes its pid
// and command line (/proc/self/cmdline) into it, which the refused run reads for its message.
// The lock is the kernel's: a holder killed with kill -9 releases it. The holder removes the file
// when it is done; a run that locked a file someone removed meanwhile (its inode no longer at the
// path) lets it go and tries again, so that two runs can never hold two different files.
#include <string>

namespace mrm::core {

class RunLock {
 public:
  // Takes the lock on `lock_path`. Throws RunLock::Busy when another process (or another lock in
  // this one) holds it, std::runtime_error when the file cannot be opened.
  explicit RunLock(std::string lock_path);
  ~RunLock();  // removes the file, then releases the lock
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

  struct Busy {
    std::string holder;  // "pid N (COMMAND LINE)", or "another process" when it cannot be read
  };

  // This process's command line, arguments joined by spaces (argv[0] by its last component).
  static std::string own_command_line();

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace mrm::core
