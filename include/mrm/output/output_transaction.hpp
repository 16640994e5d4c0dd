#pragma once
// An output directory replaced as one transaction: a reader sees DIR's old content whole or its
// new content whole, never a mix, and a run that fails, is interrupted or killed leaves DIR as it
// was.
//
// How: every file is written into a staging directory beside DIR, in the same parent
// (`BASE.mrm-staging-PID-SEQ`, BASE = DIR's last component), so that commit() can swap the two
// directories with one renameat2(RENAME_EXCHANGE) (or rename(2) when DIR does not exist yet),
// then removes the old content, which is now under the staging name. What a reader sees:
//   - before commit: DIR unchanged (old content, or no DIR); the staging directory beside it;
//   - the swap is one system call: from then on DIR holds the new content, complete;
//   - after the swap the old content is removed from under the staging name. A reader that still
//     has the old directory open (cwd, a directory fd) sees it emptied; opening DIR/... again
//     gives the new content. A reader that opens DIR/a and later DIR/b by path can straddle a
//     commit; a reader that opens DIR once and reads relative to it (openat) cannot.
// Leftovers: SIGINT, SIGTERM and SIGHUP remove the staging directory when the program called
// remove_output_staging_on_signals(); a `kill -9` leaves it, and the next transaction on the same
// DIR removes every `BASE.mrm-staging-PID-*` whose process no longer exists.
// One writer: the transaction holds PARENT/.BASE.mrm-lock (mrm/core/run_lock.hpp) from its
// construction to its destruction; a second transaction on the same DIR, in this process or
// another, is refused with an InputError naming the holder's pid and command line.
// Files are written without following symbolic links (mrm/core/no_follow.hpp).
//
// Which directories may be replaced: a DIR that does not exist, an empty one, or one written by
// an OutputTransaction, recognised by its list of files (kMarkerName, written at commit) and
// holding nothing that list does not name. Anything else (a DIR with files of the user's, or with
// files added after our run) is refused with an InputError naming DIR, at construction and again
// just before the swap: replacing the directory would delete those files, and carrying them over
// could lose one created during the swap. A symbolic link as DIR is followed: the directory it
// points to is replaced, the link stays.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace mrm {

namespace core {
class RunLock;
}  // namespace core

class OutputTransaction {
 public:
  // The file in DIR that lists what the transaction wrote (one relative path a line).
  static constexpr const char* kMarkerName = ".mrm-output";

  // Checks DIR (InputError at "command line: --out" when it may not be replaced), removes stale
  // staging directories of dead processes and creates this one (and DIR's missing parents).
  // Other failures throw std::runtime_error naming DIR.
  explicit OutputTransaction(std::string dir);
  ~OutputTransaction();  // without commit(): removes the staging directory; DIR unchanged
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  // Where to write the file that will be DIR/name at commit. `name` is relative and may hold
  // subdirectories ("figures/rmse.png"; they are created); "..", absolute names and the marker's
  // name are rejected (std::invalid_argument). Safe to call from several threads.
  std::string temp_path(const std::string& name);
  void write_text(const std::string& name, const std::string& text);
  // The directory that becomes DIR at commit; whatever is created in it (e.g. by a script) is
  // part of the transaction.
  const std::string& staging_dir() const noexcept { return staging_; }
  // DIR as given (for messages).
  const std::string& dir() const noexcept { return dir_; }
  // Writes the marker, re-checks DIR and swaps. Throws (InputError or std::runtime_error naming
  // DIR) with DIR unchanged; the old content's removal afterwards is best effort (a leftover is
  // removed by the next transaction).
  void commit();

 private:
  void remove_created_parents() noexcept;

  std::string dir_;                           // as given
  std::string target_;                        // DIR with a symbolic link resolved, absolute
  std::string staging_;                       // absolute
  std::vector<std::string> created_parents_;  // DIR's parents made here, outermost first
  std::mutex mutex_;                          // temp_path() from several threads
  std::unique_ptr<core::RunLock> lock_;       // PARENT/.BASE.mrm-lock (mrm/core/run_lock.hpp)
  int signal_slot_ = -1;
  int lock_slot_ = -1;  // the lock file, removed by the signal handler too
  bool committed_ = false;
};

// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove the staging directories of the
// transactions alive at that moment (async-signal-safe system calls only) and then let the signal
// terminate the process as it would have. For programs (the CLI), not for libraries that embed
// mrm: call once from main().
void remove_output_staging_on_signals();

}  // namespace mrm
