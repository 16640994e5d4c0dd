#pragma once
// Python controller classes as mrm::ExternalControllerFactory (python_controller.cpp).
#include <memory>
#include <string>

#include "common.hpp"
#include "mrm/simulation/external_controller.hpp"

namespace mrm::python {

// With the GIL held. InputError (at `where`) for an object that is not a controller class.
std::shared_ptr<const ExternalControllerFactory> python_controller_factory(const py::object& cls,
                                                                           const std::string& label,
                                                                           const SourceLocation& where);
// controllers={name: Class} (None: none); `argument` names it in messages.
ExternalControllers python_controllers(const py::object& controllers, const std::string& argument);
// mrm_ftc.JointSignals.
void bind_python_controller(py::module_& m);

}  // namespace mrm::python
