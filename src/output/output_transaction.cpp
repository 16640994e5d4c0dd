#include "mrm/output/output_transaction.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "mrm/core/input_error.hpp"
#include "mrm/core/no_follow.hpp"
#include "mrm/core/run_lock.hpp"

namespace mrm {

namespace {

namespace fs = std::filesystem;

const SourceLocation kOutOption{"command line", 0, "--out"};
constexpr const char* kStagingInfix = ".mrm-staging-";

// ---- removal with system calls only (also used from the signal handler) ----

bool is_dot_or_dotdot(const char* n) { return n[0] == '.' && (n[1] == '\0' || (n[1] == '.' && n[2] == '\0')); }

// Removes `name` (relative to the directory fd `parent`, or a path with AT_FDCWD) and, if it is a
// directory, everything under it. Async-signal-safe: openat, getdents64, unlinkat, close. Entries
// removed while a directory is being read can make getdents64 skip others, hence the passes.
void remove_tree_at(int parent, const char* name, int depth) {
  if (::unlinkat(parent, name, 0) == 0 || errno == ENOENT) return;
  if ((errno != EISDIR && errno != EPERM) || depth > 64) return;
  for (int pass = 0; pass < 4; ++pass) {
    const int fd = ::openat(parent, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    alignas(8) char buf[2048];
    for (;;) {
      const ssize_t n = ::getdents64(fd, buf, sizeof buf);
      if (n <= 0) break;
      for (ssize_t off = 0; off < n;) {
        const auto* d = reinterpret_cast<const struct dirent64*>(buf + off);
        off += d->d_reclen;
        if (!is_dot_or_dotdot(d->d_name)) remove_tree_at(fd, d->d_name, depth + 1);
      }
    }
    ::close(fd);
    if (::unlinkat(parent, name, AT_REMOVEDIR) == 0 || errno == ENOENT) return;
  }
}

void remove_tree(const std::string& path) { remove_tree_at(AT_FDCWD, path.c_str(), 0); }

// ---- the staging directories alive in this process, for the signal handler ----

struct SignalSlot {
  std::atomic<int> state{0};  // 0 free, 1 being written, 2 holds a path
  char path[4096];
};
SignalSlot g_slots[32];
static_assert(std::atomic<int>::is_always_lock_free);

// A slot index, or -1 when all are taken or the path is too long (then only the next run's
// clean-up removes what a signal leaves).
int register_staging(const std::string& path) {
  if (path.size() >= sizeof g_slots[0].path) return -1;
  for (int i = 0; i < static_cast<int>(std::size(g_slots)); ++i) {
    int expected = 0;
    if (!g_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(2, std::memory_order_release);
    return i;
  }
  return -1;
}

void unregister_staging(int slot) {
  if (slot >= 0) g_slots[slot].state.store(0, std::memory_order_release);
}

extern "C" void remove_staging_then_die(int sig) {
  const int saved = errno;
  for (auto& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == 2) remove_tree_at(AT_FDCWD, s.path, 0);
  errno = saved;
  // SA_RESETHAND restored the default action; the signal is blocked until we return, and then
  // terminates the process as it would have without us.
  ::raise(sig);
}

// ---- which directories may be replaced ----

std::set<std::string> read_marker(const fs::path& dir) {
  std::set<std::string> names;
  std::ifstream in(dir / OutputTransaction::kMarkerName);
  if (!in) return names;
  names.insert(OutputTransaction::kMarkerName);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') names.insert(line);
  return names;
}

// Regular files and other non-directories under dir, as relative generic paths.
std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (!e.is_directory() || e.is_symlink()) files.push_back(e.path().lexically_relative(dir).generic_string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string in_quotes(const std::string& s) { return "\"" + (s.size() > 200 ? s.substr(0, 200) + "..." : s) + "\""; }

// Throws an InputError when `target` exists and is not ours to replace.
void check_replaceable(const fs::path& target, const std::string& dir_as_given) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st))
    throw InputError(kOutOption, "a directory to write the outputs in; got " + in_quotes(dir_as_given) +
                                     ", which exists and is not a directory");
  const std::set<std::string> ours = read_marker(target);
  try {
    for (const auto& f : files_under(target))
      if (!ours.count(f))
        throw InputError(kOutOption, "a new directory, an empty one, or one mrm-ftc wrote (every file listed in its " +
                                         std::string(OutputTransaction::kMarkerName) + "); got " +
                                         in_quotes(dir_as_given) + ", which holds " + in_quotes(f) +
                                         " (not written by mrm-ftc; remove it or choose another directory)");
  } catch (const fs::filesystem_error& e) {
    throw std::runtime_error("cannot read the output directory " + dir_as_given + ": " + e.code().message());
  }
}

// Removes BASE.mrm-staging-PID-* in parent whose process no longer exists (a kill -9 leftover).
void remove_stale_staging(const fs::path& parent, const std::string& base) {
  const std::string prefix = base + kStagingInfix;
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789") != dash) continue;
    const long pid = std::strtol(rest.c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH) remove_tree(it->path().string());
  }
}

std::atomic<unsigned> g_sequence{0};

// `shown` names the file in messages (its final name in DIR). Not through a planted link.
void write_file(const std::string& path, const std::string& text, const std::string& shown) {
  core::write_file(path, text, core::WriteMode::truncate, shown);
}

// The missing ancestors of p, outermost first.
std::vector<fs::path> missing_ancestors(fs::path p) {
  std::vector<fs::path> missing;
  std::error_code ec;
  while (!p.empty() && !fs::exists(p, ec) && p != p.parent_path()) {
    missing.insert(missing.begin(), p);
    p = p.parent_path();
  }
  return missing;
}

}  // namespace

OutputTransaction::OutputTransaction(std::string dir) : dir_(std::move(dir)) {
  if (dir_.empty()) throw InputError(kOutOption, "a directory name; got an empty one");
  fs::path target = fs::absolute(dir_).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();  // "out/" -> "out"
  std::error_code ec;
  if (fs::is_symlink(target, ec)) {
    target = fs::canonical(target, ec);
    if (ec)
      throw InputError(kOutOption,
                       "a directory to write the outputs in; got " + in_quotes(dir_) + ", a broken symbolic link");
  }
  if (!target.has_filename() || target == target.parent_path())
    throw InputError(kOutOption, "a directory other than the root; got " + in_quotes(dir_));
  check_replaceable(target, dir_);
  target_ = target.string();
  const fs::path parent = target.parent_path();
  const std::string base = target.filename().string();
  try {
    for (const auto& p : missing_ancestors(parent)) {
      if (!fs::create_directory(p, ec) && ec)
        throw std::runtime_error("cannot create the output directory " + dir_ + ": " + p.string() + ": " +
                                 ec.message());
      created_parents_.push_back(p.string());
    }
    // One writer per DIR (run_lock.hpp), from here until the staging (and a campaign's state
    // directory) is cleaned up.
    lock_ = std::make_unique<core::RunLock>((parent / ("." + base + ".mrm-lock")).string());
    lock_slot_ = register_staging((parent / ("." + base + ".mrm-lock")).string());
    check_replaceable(target, dir_);  // again, now that no other run of ours writes it
  } catch (const core::RunLock::Busy& busy) {
    remove_created_parents();
    throw InputError(kOutOption, "a directory no other run is writing; " + dir_ + " is being written by " +
                                     busy.holder + " (wait for it to end, or choose another directory)");
  } catch (...) {
    lock_.reset();
    unregister_staging(lock_slot_);
    remove_created_parents();
    throw;
  }
  remove_stale_staging(parent, base);
  staging_ =
      (parent / (base + kStagingInfix + std::to_string(::getpid()) + "-" + std::to_string(g_sequence++))).string();
  remove_tree(staging_);  // our PID's name: a leftover of an earlier process with the same PID
  if (!fs::create_directory(staging_, ec))
    throw std::runtime_error("cannot create the output directory " + dir_ + " (staging beside it): " + ec.message());
  signal_slot_ = register_staging(staging_);
}

OutputTransaction::~OutputTransaction() {
  if (!committed_) remove_tree(staging_);
  unregister_staging(signal_slot_);
  unregister_staging(lock_slot_);
  lock_.reset();  // removes the lock file: DIR's parents below may be empty again
  if (!committed_) remove_created_parents();
}

void OutputTransaction::remove_created_parents() noexcept {
  std::error_code ec;
  for (auto p = created_parents_.rbegin(); p != created_parents_.rend(); ++p) fs::remove(*p, ec);  // only if empty
}

std::string OutputTransaction::temp_path(const std::string& name) {
  const fs::path n(name);
  bool ok = !name.empty() && n.is_relative() && name != kMarkerName;
  for (const auto& part : n)
    if (part == ".." || part == "." || part.empty()) ok = false;
  if (!ok) throw std::invalid_argument("OutputTransaction: not a relative file name: " + in_quotes(name));
  const fs::path p = fs::path(staging_) / n;
  std::lock_guard<std::mutex> lock(mutex_);
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot write " + dir_ + "/" + name + ": " + ec.message());
  return p.string();
}

void OutputTransaction::write_text(const std::string& name, const std::string& text) {
  write_file(temp_path(name), text, dir_ + "/" + name);
}

void OutputTransaction::commit() {
  if (committed_) throw std::logic_error("OutputTransaction: commit() twice");
  std::string marker = "# mrm-ftc output directory: the files it wrote (a later run may replace exactly these)\n";
  try {
    for (const auto& f : files_under(staging_)) marker += f + "\n";
  } catch (const fs::filesystem_error& e) {
    throw std::runtime_error("cannot write " + dir_ + ": " + e.code().message());
  }
  write_file(staging_ + "/" + kMarkerName, marker, dir_ + "/" + kMarkerName);
  check_replaceable(target_, dir_);  // again: files may have appeared in DIR while we ran
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(target_, ec));
  int rc = exists ? ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE)
                  : ::rename(staging_.c_str(), target_.c_str());
  if (rc != 0 && exists && errno == ENOENT) rc = ::rename(staging_.c_str(), target_.c_str());  // DIR vanished meanwhile
  if (rc != 0) {
    const int err = errno;
    if (err == EINVAL || err == ENOSYS || err == EOPNOTSUPP)
      throw std::runtime_error("cannot replace " + dir_ +
                               " in one step: its file system does not support "
                               "renameat2(RENAME_EXCHANGE) (" +
                               std::strerror(err) + "); write to a new directory");
    throw std::runtime_error("cannot replace " + dir_ + ": " + std::strerror(err));
  }
  committed_ = true;
  if (exists) remove_tree(staging_);  // the old content, now under the staging name
}

void remove_output_staging_on_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;  // e.g. nohup: keep ignoring
    struct sigaction sa {};
    sa.sa_handler = remove_staging_then_die;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    ::sigaction(sig, &sa, nullptr);
  }
}

}  // namespace mrm
