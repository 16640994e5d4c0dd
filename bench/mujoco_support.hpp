#pragma once
// MuJoCo handles and MJCF loading shared by the reference tests (tests/mujoco/) and the
// comparison program (bench/mujoco_compare.cpp).
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <string>

namespace mrm_mujoco {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Compiles MJCF text with MuJoCo from its virtual file system (no temporary file). Returns null
// and fills `error` when MuJoCo refuses it.
inline MjModelPtr load_mjcf(const std::string& xml, std::string& error) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "mrm_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    error = "mj_makeEmptyFileVFS failed";
    return nullptr;
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char message[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), message, sizeof message);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) error = std::string("mj_loadXML: ") + message;
  return MjModelPtr(m);
}

}  // namespace mrm_mujoco
