#pragma once
// What built this program: the version (CMakeLists.txt's project(), mrm/version.hpp), the source
// revision and the build type. The revision is `git describe --always --dirty` at build time
// ("unknown" outside a git checkout); it lives in one generated file (cmake/write_build_info.cmake)
// so that a new commit recompiles only that file. Every output's provenance block records these.
namespace mrm {

struct BuildInfo {
  const char* version;     // e.g. "0.4.0"
  const char* revision;    // e.g. "8779637a1b2c-dirty", or "unknown"
  const char* build_type;  // CMAKE_BUILD_TYPE, e.g. "Release"
};

const BuildInfo& build_info() noexcept;

}  // namespace mrm
