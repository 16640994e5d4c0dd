// type: python (mrm/simulation/external_controller.hpp): the spec of an external controller and
// the factory's entry for it.
#include "mrm/simulation/external_controller.hpp"

#include "mrm/core/input_error.hpp"
#include "mrm/simulation/gain_reader.hpp"

namespace mrm {

std::string external_controller_unavailable() {
  return "a controller type the CLI can build; type python names a Python class, and Python controllers run "
         "from the module mrm_ftc only (mrm_ftc.simulate(..., controller=Class), mrm_ftc.campaign / mrm_ftc.tune"
         "(..., controllers={name: Class}); one thread, not under MPI: docs/python.md)";
}

void bind_external(ControllerSpec& spec, const std::shared_ptr<const ExternalControllerFactory>& factory) {
  spec.type = kExternalControllerType;
  spec.external = factory;
  spec.name = factory->class_name();
  spec.library = factory->source_file();
  spec.library_sha256 = factory->source_sha256();
}

ControllerSpec external_controller_spec(const std::shared_ptr<const ExternalControllerFactory>& factory,
                                        const SourceLocation& where) {
  ControllerSpec spec;
  spec.where = where;
  bind_external(spec, factory);
  return spec;
}

std::unique_ptr<ArmController> make_external_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  if (!spec.external) throw InputError(spec.where, external_controller_unavailable());
  require_reference(spec, ctx.has_reference);
  std::unique_ptr<ArmController> c = spec.external->make(spec, ctx);
  if (ctx.resolved) {  // after make(): its GainReader starts the record afresh
    ctx.resolved->external = spec.external;
    ctx.resolved->name = spec.name;
    ctx.resolved->library = spec.library;
    ctx.resolved->library_sha256 = spec.library_sha256;
  }
  return c;
}

}  // namespace mrm
