#include "mrm/core/data_dirs.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#ifndef MRM_INSTALLED_DATA_DIR
#define MRM_INSTALLED_DATA_DIR "/usr/local/share/mrm"
#endif

namespace mrm {
namespace {

namespace fs = std::filesystem;

// The directory of the file (executable or shared object) this code was linked into. dladdr
// names shared objects by the path they were loaded from; the main program is better named by
// /proc/self/exe (dladdr may give argv[0], relative to a working directory since left).
fs::path own_binary_dir() {
  std::error_code ec;
  const fs::path self = fs::canonical("/proc/self/exe", ec);
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&own_binary_dir), &info) != 0 && info.dli_fname != nullptr &&
      fs::path(info.dli_fname).is_absolute()) {
    const fs::path object = fs::canonical(info.dli_fname, ec);
    if (!ec) return object.parent_path();
  }
  return self.empty() ? fs::path() : self.parent_path();
}

// The nearest ANCESTOR/share/mrm of the binary's directory (itself included, 4 levels up).
fs::path data_root_near_binary() {
  std::error_code ec;
  fs::path dir = own_binary_dir();
  for (int up = 0; up <= 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
    fs::path candidate = dir / "share" / "mrm";
    if (fs::is_directory(candidate, ec)) return candidate;
    if (dir == dir.root_path()) break;
  }
  return {};
}

}  // namespace

std::string shipped_data_dir(const std::string& kind) {
  std::string own_variable = "MRM_";
  for (char c : kind) own_variable += static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  own_variable += "_DIR";
  if (const char* v = std::getenv(own_variable.c_str()); v != nullptr && *v != '\0') return v;
  if (const char* v = std::getenv("MRM_DATA_DIR"); v != nullptr && *v != '\0') return (fs::path(v) / kind).string();
  static const fs::path near_binary = data_root_near_binary();  // the binary does not move while it runs
  if (!near_binary.empty()) return (near_binary / kind).string();
  return (fs::path(MRM_INSTALLED_DATA_DIR) / kind).string();
}

}  // namespace mrm
