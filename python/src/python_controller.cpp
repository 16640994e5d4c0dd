// Python controllers (docs/python.md "Your own controller in Python"): a class with
// update(signals, dt) -> u and optionally reset(signals), built as Class(joint, **gains) once per
// module and run, through mrm::ExternalControllerFactory (type: python), wherever the library
// runs a controller: simulate, campaign, tune. Each call into Python takes the GIL, so these
// controllers run on one thread at a time; their update allocates (Python objects) and is outside
// the no-allocation rule of the built-in laws.
#include <cmath>
#include <fstream>
#include <sstream>

#include "common.hpp"
#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/simulation/external_controller.hpp"
#include "mrm/simulation/gain_reader.hpp"
#include "python_controller.hpp"

namespace mrm::python {
namespace {

// What the Python object `signals` shows (mrm_ftc.JointSignals, read-only attributes); one per
// joint controller, rewritten in place before each call (no allocation).
struct SignalsView {
  JointSignals s;
};

std::string type_name(const py::handle& obj) { return py::str(py::type::of(obj).attr("__qualname__")); }

// The Python exception now set, as "Type: message", cleared.
std::string fetch_error() {
  py::error_already_set e;
  std::string text = e.what();
  const auto nl = text.find('\n');
  if (nl != std::string::npos) text.resize(nl);
  return text;
}

class PythonClassFactory;

// One module's Python controller behind the JointController interface.
class PythonJointController final : public JointController {
 public:
  PythonJointController(const PythonClassFactory& factory, py::object instance, int joint);
  PythonJointController(const PythonJointController&) = delete;
  PythonJointController& operator=(const PythonJointController&) = delete;
  ~PythonJointController() override {
    const py::gil_scoped_acquire gil;
    update_ = py::object();
    reset_ = py::object();
    signals_ = py::object();
    dt_ = py::object();
    instance_ = py::object();
  }

  void reset(const JointSignals& initial) noexcept override {
    const py::gil_scoped_acquire gil;
    view_->s = initial;
    failed_ = false;
    if (!reset_) return;
    PyObject* r = PyObject_CallOneArg(reset_.ptr(), signals_.ptr());
    if (r == nullptr) return fail("reset raised " + fetch_error(), initial.t);
    Py_DECREF(r);
  }

  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override {
    if (!(std::isfinite(dt) && dt > 0.0)) return ControlStatus::invalid_period;
    const py::gil_scoped_acquire gil;
    if (failed_) return ControlStatus::failed;
    view_->s = in;
    if (dt != dt_value_) {
      dt_ = py::float_(dt);
      dt_value_ = dt;
    }
    PyObject* args[] = {signals_.ptr(), dt_.ptr()};
    PyObject* r = PyObject_Vectorcall(update_.ptr(), args, 2, nullptr);
    if (r == nullptr) {
      fail("update raised " + fetch_error(), in.t);
      return ControlStatus::failed;
    }
    double out = 0.0;
    const bool number = PyFloat_Check(r) || (PyLong_Check(r) && !PyBool_Check(r)) ||
                        (!PyBool_Check(r) && !PyUnicode_Check(r) && PyObject_HasAttrString(r, "__float__") &&
                         !PyObject_HasAttrString(r, "__len__"));
    if (number) {
      out = PyFloat_AsDouble(r);
      if (out == -1.0 && PyErr_Occurred()) {
        Py_DECREF(r);
        fail("update returned a value that float() refuses: " + fetch_error(), in.t);
        return ControlStatus::failed;
      }
    }
    const std::string got = number ? std::string() : type_name(r);
    Py_DECREF(r);
    if (!number) {
      fail("update returned " + got + ", not a number (the MOTOR-side command, N m)", in.t);
      return ControlStatus::failed;
    }
    if (!std::isfinite(out)) {
      u = 0.0;
      return ControlStatus::non_finite;
    }
    u = out;
    return ControlStatus::ok;
  }

 private:
  // The episode stops (ControlStatus::failed: a diverged row, DivergenceCause::controller_failed);
  // the reason goes to sys.stderr, one line.
  void fail(const std::string& what, double t) noexcept;

  const PythonClassFactory& factory_;
  py::object instance_, update_, reset_, signals_, dt_;
  SignalsView* view_ = nullptr;
  double dt_value_ = std::nan("");
  int joint_;
  bool failed_ = false;
};

class PythonClassFactory final : public ExternalControllerFactory {
 public:
  // With the GIL held. Throws InputError (at `where`) for an object that is not such a class.
  PythonClassFactory(py::object cls, const std::string& label, const SourceLocation& where)
      : cls_(std::move(cls)), label_(label) {
    const py::module_ inspect = py::module_::import("inspect");
    auto bad = [&](const std::string& what) {
      return InputError(where,
                        "a Python controller class: Class(joint) with update(signals, dt) -> u and "
                        "optionally reset(signals) (docs/python.md); " +
                            label_ + " " + what);
    };
    if (!PyCallable_Check(cls_.ptr())) throw bad("is a " + type_name(cls_) + ", not callable as Class(joint)");
    const py::object update = py::getattr(cls_, "update", py::none());
    if (update.is_none() || !PyCallable_Check(update.ptr())) throw bad("has no method update");
    const py::object reset = py::getattr(cls_, "reset", py::none());
    if (!reset.is_none() && !PyCallable_Check(reset.ptr())) throw bad("has a reset that is not a method");
    py::object sig;
    try {
      sig = inspect.attr("signature")(cls_);
    } catch (const py::error_already_set& e) {
      throw bad(std::string("has no signature inspect can read: ") + e.what());
    }
    // The gain schema: the keyword parameters after `joint` with numeric (int or float) defaults.
    bool first = true;
    for (const auto& item : sig.attr("parameters").attr("values")()) {
      const py::object p = py::reinterpret_borrow<py::object>(item);
      const std::string name = py::str(p.attr("name"));
      const std::string kind = py::str(p.attr("kind").attr("name"));
      const py::object def = p.attr("default");
      const bool has_default = !def.is(p.attr("empty"));
      if (first) {
        first = false;
        if (kind == "POSITIONAL_ONLY" || kind == "POSITIONAL_OR_KEYWORD" || kind == "VAR_POSITIONAL") continue;
        throw bad("does not take the joint index as its first argument (Class(joint))");
      }
      if (kind == "VAR_POSITIONAL" || kind == "VAR_KEYWORD") continue;
      if (!has_default) throw bad("needs argument " + name + " beyond the joint (Class(joint) must work)");
      const bool numeric =
          !py::isinstance<py::bool_>(def) && (py::isinstance<py::float_>(def) || py::isinstance<py::int_>(def));
      if (!numeric || kind == "POSITIONAL_ONLY") continue;  // not a gain: left at its default
      const double v = def.cast<double>();
      if (!std::isfinite(v)) throw bad("has gain " + name + " with a non-finite default");
      names_.push_back(name);
      defaults_.push_back(v);
    }
    if (first) throw bad("takes no argument (Class(joint) passes the joint index)");
    class_name_ = py::str(cls_.attr("__module__")).cast<std::string>() + "." +
                  py::str(py::getattr(cls_, "__qualname__", py::str(type_name(cls_)))).cast<std::string>();
    // The class's file (through its module), else its update's (a module not in sys.modules).
    for (const py::object& of : {cls_, update}) {
      try {
        const py::object f = inspect.attr("getsourcefile")(of);
        if (!f.is_none()) file_ = py::str(py::module_::import("os.path").attr("abspath")(f));
      } catch (const py::error_already_set&) {
        file_.clear();  // none: defined in an interactive session, or built in
      }
      if (!file_.empty()) break;
    }
    if (!file_.empty()) {
      std::ifstream in(file_, std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      if (in)
        sha256_ = sha256_hex(s.str());
      else
        file_.clear();
    }
  }
  PythonClassFactory(const PythonClassFactory&) = delete;
  PythonClassFactory& operator=(const PythonClassFactory&) = delete;
  ~PythonClassFactory() override {
    const py::gil_scoped_acquire gil;
    cls_ = py::object();
  }

  std::unique_ptr<ArmController> make(const ControllerSpec& spec, const ControllerContext& ctx) const override {
    const int n = ctx.model.dof();
    GainReader reader(spec, "python " + class_name_, n, ctx.resolved);
    std::vector<std::vector<double>> per_joint(static_cast<std::size_t>(n), defaults_);
    reader.apply_named(names_, per_joint);
    reader.reject_unknown();
    for (const OptionEntry& o : spec.options)
      throw InputError(o.where, "no options for a Python controller (its keyword arguments are gains: numbers)");
    const py::gil_scoped_acquire gil;
    std::vector<std::unique_ptr<JointController>> joints;
    for (int i = 0; i < n; ++i) {
      py::dict kwargs;
      for (std::size_t k = 0; k < names_.size(); ++k)
        kwargs[py::str(names_[k])] = per_joint[static_cast<std::size_t>(i)][k];
      py::object instance;
      try {
        instance = cls_(i, **kwargs);
      } catch (py::error_already_set& e) {
        throw InputError(spec.where, "a Python controller that constructs as " + class_name_ + "(" + std::to_string(i) +
                                         ", **gains); it raised " + first_line(e.what()));
      }
      joints.push_back(std::make_unique<PythonJointController>(*this, std::move(instance), i));
    }
    return std::make_unique<DecentralizedController>(std::move(joints));
  }

  std::string class_name() const override { return class_name_; }
  std::string source_file() const override { return file_; }
  std::string source_sha256() const override { return sha256_; }
  const std::string& label() const noexcept { return label_; }

 private:
  static std::string first_line(std::string s) {
    const auto nl = s.find('\n');
    if (nl != std::string::npos) s.resize(nl);
    return s;
  }
  py::object cls_;
  std::string label_, class_name_, file_, sha256_;
  std::vector<std::string> names_;
  std::vector<double> defaults_;
};

PythonJointController::PythonJointController(const PythonClassFactory& factory, py::object instance, int joint)
    : factory_(factory), instance_(std::move(instance)), joint_(joint) {
  update_ = py::getattr(instance_, "update", py::none());
  if (update_.is_none() || !PyCallable_Check(update_.ptr()))
    throw InputError(factory.label(), 0, "", "a Python controller instance with a method update");
  const py::object reset = py::getattr(instance_, "reset", py::none());
  if (!reset.is_none()) reset_ = reset;
  signals_ = py::cast(SignalsView{}, py::return_value_policy::move);
  view_ = signals_.cast<SignalsView*>();
}

void PythonJointController::fail(const std::string& what, double t) noexcept {
  failed_ = true;
  try {
    const std::string line = "mrm_ftc: Python controller " + factory_.class_name() + " (joint " +
                             std::to_string(joint_) + ", t = " + py::str(py::float_(t)).cast<std::string>() +
                             " s): " + what + "; this run stops as diverged (controller_failed)\n";
    py::module_::import("sys").attr("stderr").attr("write")(line);
  } catch (py::error_already_set&) {
    PyErr_Clear();  // nowhere to say it: the row's cause still says it
  }
}

}  // namespace

std::shared_ptr<const ExternalControllerFactory> python_controller_factory(const py::object& cls,
                                                                           const std::string& label,
                                                                           const SourceLocation& where) {
  return std::make_shared<const PythonClassFactory>(cls, label, where);
}

ExternalControllers python_controllers(const py::object& controllers, const std::string& argument) {
  ExternalControllers out;
  if (controllers.is_none()) return out;
  const SourceLocation where{"mrm_ftc", 0, argument};
  if (!py::isinstance<py::dict>(controllers))
    throw InputError(where, "a dict {name: Class} of Python controller classes; got " + type_name(controllers));
  for (const auto& [k, v] : controllers.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k)) throw InputError(where, "names (str) as the keys; got " + type_name(k));
    const std::string name = k.cast<std::string>();
    const SourceLocation at{"mrm_ftc", 0, argument + "[\"" + name + "\"]"};
    out.push_back(ExternalController{
        name, python_controller_factory(py::reinterpret_borrow<py::object>(v), argument + "[\"" + name + "\"]", at)});
  }
  return out;
}

void bind_python_controller(py::module_& m) {
  py::class_<SignalsView>(m, "JointSignals",
                          "What one module's Python controller sees (read-only; the same object each call, "
                          "rewritten in place: copy a value to keep it).")
      .def_property_readonly(
          "t", [](const SignalsView& v) { return v.s.t; }, "s, the module's clock")
      .def_property_readonly(
          "q", [](const SignalsView& v) { return v.s.q; }, "rad, own encoder")
      .def_property_readonly(
          "dq", [](const SignalsView& v) { return v.s.dq; }, "rad/s, own velocity estimate")
      .def_property_readonly(
          "tau_s", [](const SignalsView& v) { return v.s.tau_s; }, "N m, JOINT side: own torque sensor")
      .def_property_readonly(
          "q_ref", [](const SignalsView& v) { return v.s.q_ref; }, "rad")
      .def_property_readonly(
          "dq_ref", [](const SignalsView& v) { return v.s.dq_ref; }, "rad/s")
      .def_property_readonly(
          "ddq_ref", [](const SignalsView& v) { return v.s.ddq_ref; }, "rad/s^2")
      .def_property_readonly(
          "u_prev", [](const SignalsView& v) { return v.s.u_prev; }, "N m, MOTOR side: the command issued last period")
      .def("__repr__", [](const SignalsView& v) { return "<mrm_ftc.JointSignals t=" + std::to_string(v.s.t) + ">"; });
}

}  // namespace mrm::python
