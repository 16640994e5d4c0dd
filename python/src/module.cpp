// The Python module mrm_ftc: the library from NumPy (docs/python.md).
#include "common.hpp"
#include "mrm/version.hpp"

PYBIND11_MODULE(mrm_ftc, m) {
  m.doc() =
      "mrm_ftc: decentralized fault-tolerant control of modular robot manipulators (the mrm C++ library).\n\n"
      "SI units throughout: rad, rad/s, s, N m. Torques are MOTOR side unless named tau_s (the joint torque\n"
      "sensor, JOINT side). See docs/python.md.";
  m.attr("__version__") = mrm::kVersion;  // the project's version (CMake's project(), mrm/version.hpp)
  mrm::python::bind_input_error(m);
  mrm::python::bind_simulate(m);
  mrm::python::bind_simulator(m);
  mrm::python::bind_controllers(m);
  mrm::python::bind_campaign(m);
  mrm::python::bind_reproduce(m);
  mrm::python::bind_python_controller(m);
  mrm::python::bind_benchmark(m);
}
