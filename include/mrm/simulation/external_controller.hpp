#pragma once
// Controllers built outside the library's own code at run time, without the library knowing how:
// `type: python` (the module mrm_ftc implements ExternalControllerFactory with pybind11; this
// header has no Python dependency). A ControllerSpec of type python carries its factory
// (ControllerSpec::external); the controller factory calls it once per run (each episode of a
// campaign, each tuning evaluation). A file given to the CLI cannot name one: a `type: python`
// spec without a factory is an InputError saying that Python controllers run from mrm_ftc.
#include <memory>
#include <string>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/simulation/controller_factory.hpp"

namespace mrm {

class ExternalControllerFactory {
 public:
  ExternalControllerFactory() = default;
  ExternalControllerFactory(const ExternalControllerFactory&) = delete;
  ExternalControllerFactory& operator=(const ExternalControllerFactory&) = delete;
  virtual ~ExternalControllerFactory() = default;
  // One controller for one run, with spec's gains (InputError at their file, line and key for an
  // unknown or invalid one); ctx.resolved (if set) receives the gains as resolved.
  virtual std::unique_ptr<ArmController> make(const ControllerSpec& spec, const ControllerContext& ctx) const = 0;
  // For provenance and messages: the class (e.g. "pd_joint.PdJoint"), the file that defines it
  // ("" if none) and that file's SHA-256 ("" if none).
  virtual std::string class_name() const = 0;
  virtual std::string source_file() const = 0;
  virtual std::string source_sha256() const = 0;
};

// One external controller as the caller names it (mrm_ftc's controllers={name: Class}).
struct ExternalController {
  std::string name;
  std::shared_ptr<const ExternalControllerFactory> factory;
};
using ExternalControllers = std::vector<ExternalController>;

// The spec of a `type: python` controller made by `factory` (its default gains), named by `where`.
ControllerSpec external_controller_spec(const std::shared_ptr<const ExternalControllerFactory>& factory,
                                        const SourceLocation& where);

// Sets spec's factory (a `type: python` spec from a file) and its provenance fields (name: the
// class, library: its file, library_sha256).
void bind_external(ControllerSpec& spec, const std::shared_ptr<const ExternalControllerFactory>& factory);

// The word a file writes for it, and the message for a file that names one where no factory can
// be given (the CLI, MPI).
inline constexpr const char* kExternalControllerType = "python";
std::string external_controller_unavailable();

}  // namespace mrm
