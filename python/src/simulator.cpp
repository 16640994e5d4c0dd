// mrm_ftc.Simulator: a scenario's plant stepped one control period at a time with torques
// computed in Python (mrm::Simulator::reset / step).
#include <cmath>
#include <stdexcept>

#include "common.hpp"
#include "mrm/plant/plant.hpp"

namespace mrm::python {
namespace {

class PySimulator {
 public:
  explicit PySimulator(const py::object& scenario_arg) {
    const Scenario scenario = load_scenario_arg(scenario_arg);
    sim_ = make_simulator_for(scenario, "");
    u_ = Eigen::VectorXd::Zero(sim_->dof());
    sim_->reset();
  }
  void reset() {
    sim_->reset();
    failed_.clear();
  }
  void step(const py::object& u_obj) {
    const auto u = numbers_only(u_obj, "Simulator.step: u");
    if (u.ndim() != 1 || u.shape(0) != sim_->dof())
      throw std::invalid_argument("Simulator.step: u must be a 1-D array of " + std::to_string(sim_->dof()) +
                                  " motor-side torques (N m), got shape " + shape_text(u));
    if (!failed_.empty())
      throw std::runtime_error("Simulator.step: the plant failed earlier (" + failed_ + "); call reset()");
    std::copy(u.data(), u.data() + sim_->dof(), u_.data());
    // NaN and inf alike: saturating an infinite command at the limits would hide it.
    for (int i = 0; i < sim_->dof(); ++i)
      if (!std::isfinite(u_[i]))
        throw std::invalid_argument("Simulator.step: u must hold finite torques (N m, motor side); u[" +
                                    std::to_string(i) + "] is " + (std::isnan(u_[i]) ? "nan" : "inf"));
    PlantStatus st;
    {
      py::gil_scoped_release release;
      st = sim_->step(u_);
    }
    if (st != PlantStatus::ok) {
      failed_ = to_string(st);
      throw std::runtime_error(std::string("Simulator.step: plant: ") + failed_ +
                               " at t = " + std::to_string(sim_->time()) + " s");
    }
  }
  const Simulator& sim() const { return *sim_; }

 private:
  static std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
  }
  std::unique_ptr<Simulator> sim_;
  Eigen::VectorXd u_;
  std::string failed_;
};

}  // namespace

void bind_simulator(py::module_& m) {
  py::class_<PySimulator>(m, "Simulator",
                          "A scenario's plant (robot, disturbance, faults, sensors, reference), stepped one control\n"
                          "period at a time with motor-side torques computed by the caller. The scenario's controller\n"
                          "is not used; its simulation.duration does not limit stepping. Stepping with the commands\n"
                          "u{j} that simulate() records for an open_loop scenario reproduces its states bitwise.")
      .def(py::init<const py::object&>(), py::arg("scenario"),
           "Simulator(scenario): scenario is a path or a dict (as for simulate()). Starts reset(). Raises InputError.")
      .def("reset", &PySimulator::reset,
           "Back to t = 0 in the scenario's initial state (sensor noise restarted from its seed); the sensors are\n"
           "sampled with the command held at zero.")
      .def("step", &PySimulator::step, py::arg("u"),
           "step(u): one control period [t, t + control_period) with u (1-D array of n, MOTOR side, N m) held\n"
           "(zero-order hold), through the scenario's saturation and faults; then the sensors are sampled at the new\n"
           "t. Raises RuntimeError if the integrator fails (a non-finite or singular state; reset() to go on).\n"
           "The GIL is released while it runs.")
      .def_property_readonly(
          "n", [](const PySimulator& s) { return s.sim().dof(); }, "int: number of joints.")
      .def_property_readonly(
          "t", [](const PySimulator& s) { return s.sim().time(); }, "float: time t_k, s.")
      .def_property_readonly(
          "k", [](const PySimulator& s) { return s.sim().step_index(); }, "int: control periods stepped since reset().")
      .def_property_readonly(
          "control_period", [](const PySimulator& s) { return s.sim().scenario().simulation.control_period; },
          "float: the scenario's control period, s (one step()).")
      .def_property_readonly(
          "q", [](const PySimulator& s) { return to_array(s.sim().state().q); },
          "numpy.ndarray (n,): joint positions at t, rad (true, not measured). A copy.")
      .def_property_readonly(
          "dq", [](const PySimulator& s) { return to_array(s.sim().state().dq); },
          "numpy.ndarray (n,): joint velocities at t, rad/s (true). A copy.")
      .def_property_readonly(
          "tau_s", [](const PySimulator& s) { return to_array(s.sim().sensor_torque()); },
          "numpy.ndarray (n,): torque-sensor torques at t, JOINT side, N m (true, with the command of the\n"
          "last step still held). A copy.")
      .def_property_readonly(
          "q_meas", [](const PySimulator& s) { return to_array(s.sim().measured_q()); },
          "numpy.ndarray (n,): encoder positions at t as a controller sees them (noise, quantization), rad.")
      .def_property_readonly(
          "dq_meas", [](const PySimulator& s) { return to_array(s.sim().measured_dq()); },
          "numpy.ndarray (n,): measured joint velocities at t, rad/s.")
      .def_property_readonly(
          "tau_s_meas", [](const PySimulator& s) { return to_array(s.sim().measured_tau_s()); },
          "numpy.ndarray (n,): measured torque-sensor torques at t, JOINT side, N m.")
      .def_property_readonly(
          "has_reference", [](const PySimulator& s) { return s.sim().has_reference(); },
          "bool: whether the scenario gives a reference (else q_ref, dq_ref, ddq_ref are zero).")
      .def_property_readonly(
          "q_ref", [](const PySimulator& s) { return to_array(s.sim().q_ref()); },
          "numpy.ndarray (n,): the reference at t, rad.")
      .def_property_readonly(
          "dq_ref", [](const PySimulator& s) { return to_array(s.sim().dq_ref()); },
          "numpy.ndarray (n,): the reference velocity at t, rad/s.")
      .def_property_readonly(
          "ddq_ref", [](const PySimulator& s) { return to_array(s.sim().ddq_ref()); },
          "numpy.ndarray (n,): the reference acceleration at t, rad/s^2.");
}

}  // namespace mrm::python
