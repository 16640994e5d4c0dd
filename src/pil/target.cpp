#include "mrm/pil/target.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>

#include "mrm/core/child_process.hpp"
#include "mrm/core/data_dirs.hpp"
#include "mrm/core/input_error.hpp"

namespace mrm::pil {

using core::ChildProcess;
using core::IoStatus;

const std::vector<Target>& targets() {
  static const std::vector<Target> t = {
      {"m4f", "mps2-an386", "Cortex-M4F", 4, "mrm_joint_m4f.elf"},
      {"m7", "mps2-an500", "Cortex-M7", 8, "mrm_joint_m7.elf"},
  };
  return t;
}

const Target& target_named(const std::string& name, const SourceLocation& where) {
  std::string list;
  for (const Target& t : targets()) {
    if (t.name == name) return t;
    list += (list.empty() ? "" : ", ") + t.name + " (" + t.cpu + ")";
  }
  throw InputError(where, fmt::format("a target: one of {} (got \"{}\")", list, name));
}

std::string firmware_image(const Target& target, const std::string& path, const SourceLocation& where) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!path.empty()) {
    if (!fs::is_regular_file(path, ec)) throw InputError(where, "a firmware image file (" + path + " does not exist)");
    return path;
  }
  const fs::path shipped = fs::path(shipped_data_dir("firmware")) / target.image;
  if (!fs::is_regular_file(shipped, ec))
    throw InputError(where, fmt::format("the {} firmware image {} (not built: it needs the ARM cross toolchain, "
                                        "scripts/install_deps.sh, then cmake --build; or give --firmware FILE)",
                                        target.name, shipped.string()));
  return shipped.string();
}

std::string qemu_program() {
  const char* q = std::getenv("MRM_QEMU");
  return q && *q ? q : "qemu-system-arm";
}

std::string qemu_version() {
  try {
    ChildProcess q({qemu_program(), "--version"});
    q.close_stdin();
    std::string out;
    char buf[256];
    for (;;) {
      std::size_t got = 0;
      const IoStatus s = q.exchange(nullptr, 0, buf, sizeof buf, ChildProcess::deadline_in(10.0), nullptr, &got);
      out.append(buf, got);
      if (s != IoStatus::ok) break;
    }
    q.wait(ChildProcess::deadline_in(5.0));
    return out.substr(0, out.find('\n'));
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace mrm::pil
