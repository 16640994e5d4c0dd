// mrm::InputError -> mrm_ftc.InputError (a ValueError) carrying the CLI's one-line message and
// its parts as attributes.
#include <pybind11/eval.h>

#include "common.hpp"
#include "mrm/core/input_error.hpp"

namespace mrm::python {
namespace {
PyObject* input_error_type = nullptr;  // one reference kept for the interpreter's lifetime
}  // namespace

void bind_input_error(py::module_& m) {
  // Defined in Python so that it has a normal __init__ and attributes (a plain exception class).
  py::dict scope;
  scope["ValueError"] = py::module_::import("builtins").attr("ValueError");
  py::exec(R"(
class InputError(ValueError):
    """Bad input (a scenario, robot, controller gain or option): str(e) is the CLI's one-line
    message "FILE:LINE: KEY: EXPECTED[; got WHAT]".

    Attributes:
        file (str): the file (or label, e.g. "<dict>") the value came from; "" when unknown.
        line (int): 1-based line in that file; 0 when unknown.
        key (str): dotted key path, e.g. "controller.gains.lambda"; "" when unknown.
        expected (str): what was expected (the message's last part).
    """

    def __init__(self, message, file="", line=0, key="", expected=""):
        super().__init__(message)
        self.file = file
        self.line = line
        self.key = key
        self.expected = expected
)",
           scope);
  py::object cls = scope["InputError"];
  cls.attr("__module__") = "mrm_ftc";
  m.attr("InputError") = cls;
  input_error_type = cls.inc_ref().ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::handle cls(input_error_type);
      py::object exc = cls(e.what(), e.file(), e.line(), e.key(), e.expected());
      PyErr_SetObject(input_error_type, exc.ptr());
    }
  });
}

}  // namespace mrm::python
