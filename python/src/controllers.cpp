// mrm_ftc.JointController / ArmController: the library's controllers by themselves, for a loop
// run from Python (MuJoCo, hardware). Built by the same factory as a scenario's controller.
#include <cmath>

#include "common.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/robot_file.hpp"
#include "mrm/simulation/controller_factory.hpp"

namespace mrm::python {
namespace {

// controller.gains / controller.options as a scenario file would give them.
ControllerSpec make_spec(const std::string& label, const std::string& type, const py::object& gains,
                         const py::object& options) {
  ControllerSpec spec;
  spec.type = type;
  spec.where = {label, 0, "controller.type"};
  if (!gains.is_none())
    for (const auto& [k, v] : gains.cast<py::dict>()) {
      GainEntry g;
      g.name = py::str(k).cast<std::string>();
      g.where = {label, 0, "controller.gains." + g.name};
      if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v) ||
                                            py::isinstance<py::sequence>(v) || py::isinstance<py::array>(v)))
        throw InputError(g.where, "a number, or a list of one number per joint");
      if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v))
        g.values = {v.cast<double>()};
      else
        g.values = v.cast<std::vector<double>>();
      for (double x : g.values)
        if (!std::isfinite(x)) throw InputError(g.where, "finite numbers");
      spec.gains.push_back(g);
    }
  if (!options.is_none())
    for (const auto& [k, v] : options.cast<py::dict>()) {
      OptionEntry o;
      o.name = py::str(k).cast<std::string>();
      o.where = {label, 0, "controller.options." + o.name};
      if (py::isinstance<py::bool_>(v))
        o.value = v.cast<bool>() ? "true" : "false";
      else if (py::isinstance<py::str>(v))
        o.value = v.cast<std::string>();
      else
        throw InputError(o.where, "a boolean or a word");
      spec.options.push_back(o);
    }
  return spec;
}

double motor_number(const py::dict& motor, const char* key, const std::string& label) {
  const SourceLocation where{label, 0, std::string("motor.") + key};
  if (!motor.contains(key)) throw InputError(where, "a number (required)");
  const py::handle v = motor[key];
  if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)))
    throw InputError(where, "a number");
  const double x = v.cast<double>();
  if (!(std::isfinite(x) && x > 0.0))
    throw InputError(where, "a finite number > 0; got " + py::repr(v).cast<std::string>());
  return x;
}

// A one-module Model from a robot file's `motor:` map (the only module values a decentralized
// controller reads are its own motor's).
Model module_model(const py::dict& motor, const std::string& label) {
  for (const auto& [k, v] : motor) {
    const std::string key = py::str(k).cast<std::string>();
    if (key != "rotor_inertia" && key != "gear_ratio" && key != "torque_limits")
      throw InputError(label, 0, "motor." + key,
                       "one of rotor_inertia, gear_ratio, torque_limits (a robot file's motor keys)");
  }
  Model model;
  model.name = label;
  JointModule m;
  m.name = "module";
  m.rotor_inertia = motor_number(motor, "rotor_inertia", label);
  m.gear_ratio = motor_number(motor, "gear_ratio", label);
  if (motor.contains("torque_limits")) {
    const SourceLocation where{label, 0, "motor.torque_limits"};
    std::vector<double> lim;
    try {
      lim = motor["torque_limits"].cast<std::vector<double>>();
    } catch (const py::cast_error&) {
      throw InputError(where, "a list [min, max], N m motor side");
    }
    if (lim.size() != 2 || !std::isfinite(lim[0]) || !std::isfinite(lim[1]) || !(lim[0] < lim[1]))
      throw InputError(where, "a list [min, max] of finite numbers with min < max, N m motor side");
    m.rated_torque_min = lim[0];
    m.rated_torque_max = lim[1];
  }
  model.modules.push_back(m);
  return model;
}

Eigen::VectorXd signal(const py::dict& signals, const char* key, int n, bool required) {
  if (!signals.contains(key)) {
    if (required) throw py::key_error(std::string("signals: missing \"") + key + "\"");
    return Eigen::VectorXd::Zero(n);
  }
  const auto a = numbers_only(signals[key], std::string("signals[\"") + key + "\"]");
  if (!a || a.size() != n || a.ndim() > 1)
    throw std::invalid_argument(std::string("signals[\"") + key +
                                "\"]: " + (n == 1 ? "a number" : "an array of " + std::to_string(n)));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), n);
}

// One ArmController (decentralized: one JointController per module) with its call state.
class PyController {
 public:
  PyController(std::unique_ptr<ArmController> c, std::string type, double control_period)
      : c_(std::move(c)),
        type_(std::move(type)),
        control_period_(control_period),
        u_(Eigen::VectorXd::Zero(c_->dof())) {
    names_ = c_->diagnostic_names();
  }
  void reset(const py::dict& signals) {
    read(signals);
    c_->reset(arm_signals());
    started_ = true;
  }
  void update(const py::dict& signals, double dt) {
    read(signals);
    if (!started_) {  // as the simulator does at k = 0
      c_->reset(arm_signals());
      started_ = true;
    }
    status_ = c_->update(arm_signals(), dt, u_);
    if (status_ == ControlStatus::invalid_period)
      throw std::invalid_argument("update: dt must be finite and > 0 (s); got " + std::to_string(dt));
  }
  int dof() const { return c_->dof(); }
  const Eigen::VectorXd& u() const { return u_; }
  const std::vector<std::string>& diagnostic_names() const { return names_; }
  double diagnostic(int k, int j) const { return c_->diagnostic(k, j); }
  bool decentralized() const { return c_->decentralized(); }
  const std::string& type() const { return type_; }
  double control_period() const { return control_period_; }
  ControlStatus status() const { return status_; }

 private:
  void read(const py::dict& s) {
    const int n = c_->dof();
    if (!s.contains("t")) throw py::key_error("signals: missing \"t\"");
    const auto t = numbers_only(s["t"], "signals[\"t\"]");
    if (t.size() != 1 || t.ndim() > 1) throw std::invalid_argument("signals[\"t\"]: a number (s)");
    t_ = *t.data();
    q_ = signal(s, "q", n, true);
    dq_ = signal(s, "dq", n, true);
    tau_s_ = signal(s, "tau_s", n, true);
    q_ref_ = signal(s, "q_ref", n, false);
    dq_ref_ = signal(s, "dq_ref", n, false);
    ddq_ref_ = signal(s, "ddq_ref", n, false);
    for (const auto& [k, v] : s) {
      const std::string key = py::str(k).cast<std::string>();
      if (key != "t" && key != "q" && key != "dq" && key != "tau_s" && key != "q_ref" && key != "dq_ref" &&
          key != "ddq_ref")
        throw py::key_error("signals: unknown key \"" + key + "\" (t, q, dq, tau_s, q_ref, dq_ref, ddq_ref)");
    }
  }
  ArmSignals arm_signals() const { return ArmSignals{t_, q_, dq_, tau_s_, q_ref_, dq_ref_, ddq_ref_}; }

  std::unique_ptr<ArmController> c_;
  std::string type_;
  double control_period_;
  std::vector<std::string> names_;
  Eigen::VectorXd u_, q_, dq_, tau_s_, q_ref_, dq_ref_, ddq_ref_;
  double t_ = 0.0;
  bool started_ = false;
  ControlStatus status_ = ControlStatus::ok;
};

// Distinct C++ types for the two Python classes (pybind11 binds each type once).
struct PyJointController : PyController {
  using PyController::PyController;
};
struct PyArmController : PyController {
  using PyController::PyController;
};

double check_period(double control_period, const std::string& label) {
  if (!(std::isfinite(control_period) && control_period > 0.0))
    throw InputError(label, 0, "control_period", "a finite number of seconds > 0");
  return control_period;
}

PyJointController make_joint(const std::string& type, const py::dict& motor, const py::object& gains,
                             const py::object& options, double control_period) {
  const std::string label = "JointController";
  const Model model = module_model(motor, label);
  const ControllerContext ctx{model, check_period(control_period, label), true};
  auto c = make_controller(make_spec(label, type, gains, options), ctx);
  if (!c->decentralized())
    throw InputError(label, 0, "controller.type",
                     "a decentralized controller (\"" + type + "\" needs the whole arm: use ArmController)");
  return PyJointController(std::move(c), type, control_period);
}

PyArmController make_arm(const std::string& type, const std::string& robot, const py::object& gains,
                         const py::object& options, double control_period) {
  const std::string label = "ArmController";
  const Model model = load_robot_file(resolve_robot_path(robot, label, 0));
  const ControllerContext ctx{model, check_period(control_period, label), true};
  return PyArmController(make_controller(make_spec(label, type, gains, options), ctx), type, control_period);
}

const char* kSignalsDoc =
    "signals: a dict with t (s, the module's clock), q (rad, encoder), dq (rad/s), tau_s (N m, JOINT side:\n"
    "the joint torque sensor), and optionally q_ref (rad), dq_ref (rad/s), ddq_ref (rad/s^2), which default to 0.\n";

// update(), u and diagnostics of a controller class whose values take the form `form` gives them
// (a float for one joint, an array of n for the arm); `form_doc` and `signals_doc` name that form.
template <class C, class Form>
void bind_values(py::class_<C, PyController>& cls, Form form, const std::string& form_doc,
                 const std::string& signals_doc) {
  cls.def(
         "update",
         [form](C& c, const py::dict& s, double dt) {
           c.update(s, dt);
           return form(c, [&c](int j) { return c.u()[j]; });
         },
         py::arg("signals"), py::arg("dt"),
         ("update(signals, dt) -> " + form_doc +
          ": one control period; returns u (MOTOR side, N m). dt: s since the\n"
          "previous update (> 0). signals values are " +
          signals_doc + ".\n" + kSignalsDoc)
             .c_str())
      .def_property_readonly(
          "u", [form](const C& c) { return form(c, [&c](int j) { return c.u()[j]; }); },
          (form_doc + ": the last command, MOTOR side, N m (0 before the first update).").c_str())
      .def_property_readonly(
          "diagnostics",
          [form](const C& c) {
            py::dict d;
            for (int k = 0; k < static_cast<int>(c.diagnostic_names().size()); ++k)
              d[py::str(c.diagnostic_names()[static_cast<std::size_t>(k)])] =
                  form(c, [&c, k](int j) { return c.diagnostic(k, j); });
            return d;
          },
          ("dict[str, " + form_doc +
           "]: the controller's internal signals after the last update (e.g.\n"
           "s, the sliding variable; omega_hat, the observer's estimate in rad/s); names as the trajectory's\n"
           "columns without the joint number.")
              .c_str());
}

}  // namespace

void bind_controllers(py::module_& m) {
  m.def("controller_types", &controller_types,
        "controller_types() -> list[str]: the controller type names the factory knows (the same list the CLI's\n"
        "--controller accepts).");
  // What both controller classes share (the type, its status, reset).
  py::class_<PyController>(m, "_Controller", "The part JointController and ArmController share.")
      .def(
          "reset", [](PyController& c, const py::dict& s) { c.reset(s); }, py::arg("signals"),
          (std::string(
               "reset(signals): restart from these signals at the initial instant (the command issued last is 0);\n"
               "numbers for a JointController, arrays of n for an ArmController. update() does this on its first\n"
               "call.\n") +
           kSignalsDoc)
              .c_str())
      .def_property_readonly("type", &PyController::type, "str: the controller type.")
      .def_property_readonly(
          "status", [](const PyController& c) { return std::string(to_string(c.status())); },
          "str: the last update's status: \"ok\", or \"non_finite\" (the law produced NaN/inf; u was set to 0).")
      .def_property_readonly("control_period", &PyController::control_period, "float: the control period, s.");

  py::class_<PyJointController, PyController> joint(
      m, "JointController",
      "One joint module's controller, seeing only its own module's signals (the decentralized\n"
      "controllers). Call update() once per control period; read u (MOTOR side, N m).");
  joint.def(
      py::init(&make_joint), py::arg("type"), py::arg("motor"), py::arg("gains") = py::none(),
      py::arg("options") = py::none(), py::arg("control_period") = 1e-4,
      "JointController(type, motor, gains=None, options=None, control_period=1e-4)\n\n"
      "type: a name from controller_types() whose controller is decentralized.\n"
      "motor: the module's motor as a robot file's `motor:` map: rotor_inertia (kg m^2, MOTOR side), gear_ratio\n"
      "  (joint angle = motor angle / gear_ratio), optional torque_limits [min, max] (N m, MOTOR side, rated).\n"
      "gains: {name: number} as `controller.gains` in a scenario (docs/controllers.md); defaults are the paper's.\n"
      "options: {name: bool or word} as `controller.options`.\n"
      "control_period: s, the period the controller is designed for (> 0).\n"
      "Raises InputError (file \"JointController\", key e.g. \"controller.gains.lambda\").");
  bind_values(
      joint, [](const PyController&, const auto& at) { return py::float_(at(0)); }, "float", "numbers");

  py::class_<PyArmController, PyController> arm(
      m, "ArmController",
      "A controller for the whole arm (every type, including the centralized ones such as\n"
      "computed_torque). Decentralized types run one joint controller per module, each seeing only its\n"
      "own module's entries of the signals.");
  arm.def(py::init(&make_arm), py::arg("type"), py::arg("robot"), py::arg("gains") = py::none(),
          py::arg("options") = py::none(), py::arg("control_period") = 1e-4,
          "ArmController(type, robot, gains=None, options=None, control_period=1e-4)\n\n"
          "robot: a robot file's path (relative to the working directory) or a shipped model's name (\"mrm3\").\n"
          "gains: {name: number or list of one number per joint}; options: {name: bool or word}; as in a scenario.\n"
          "Raises InputError.")
      .def_property_readonly("n", &PyController::dof, "int: number of joints.")
      .def_property_readonly("decentralized", &PyController::decentralized,
                             "bool: whether each joint's command depends only on its own module's signals.");
  bind_values(
      arm,
      [](const PyController& c, const auto& at) {
        py::array_t<double> a(c.dof());
        for (int j = 0; j < c.dof(); ++j) a.mutable_data()[j] = at(j);
        return a;
      },
      "numpy.ndarray (n,)", "arrays of n");
}

}  // namespace mrm::python
