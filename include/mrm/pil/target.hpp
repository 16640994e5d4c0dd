#pragma once
// The processors a joint module's firmware runs on in the emulator (docs/embedded.md): QEMU's
// mps2 machines with a Cortex-M4F (single-precision FPU: the laws in float) and a Cortex-M7
// (double-precision FPU: the laws in double), and where their images are.
#include <string>
#include <vector>

#include "mrm/core/source_location.hpp"

namespace mrm::pil {

struct Target {
  std::string name;     // "m4f", "m7": what --target takes
  std::string machine;  // QEMU's -M
  std::string cpu;      // for people
  int real_size;        // sizeof(mrm_jc_real) of its firmware: 4 float, 8 double
  std::string image;    // the shipped image's file name (in shipped_data_dir("firmware"))
};

const std::vector<Target>& targets();

// The target called `name`; InputError at `where` listing the known ones otherwise.
const Target& target_named(const std::string& name, const SourceLocation& where);

// The firmware image to run: `path` when given (it must exist), else the shipped image of the
// target (BUILD/share/mrm/firmware or the installed share/mrm/firmware; $MRM_FIRMWARE_DIR first).
// InputError at `where` when it is not there, saying how to build it.
std::string firmware_image(const Target& target, const std::string& path, const SourceLocation& where);

// The QEMU program: $MRM_QEMU when set, else qemu-system-arm (found on PATH).
std::string qemu_program();
// Its `--version` first line ("QEMU emulator version 7.2.22 (Debian ...)"), for the record; ""
// when it cannot be run.
std::string qemu_version();

}  // namespace mrm::pil
