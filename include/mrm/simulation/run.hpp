#pragma once
// One way to build a run: every caller (the CLI's simulate and reproduce, studies, campaigns,
// examples, tests) turns a scenario into a simulator here, so that they all run the same thing.
#include <functional>
#include <memory>
#include <string>

#include "mrm/simulation/scenario.hpp"
#include "mrm/simulation/simulator.hpp"

namespace mrm {

// What the simulator runs instead of the built controller: `wrap` receives the controller (built,
// and checked, as the scenario says) and returns the one to run: one that records what the
// scenario's controller sees and does (the signal recorder), or one that stands for it on other
// processors (the processor-in-the-loop run's emulated modules). Empty: the controller itself.
using ControllerWrap = std::function<std::unique_ptr<ArmController>(std::unique_ptr<ArmController>)>;

// A ready simulator for the scenario; controller_type empty (or the scenario's own type) = the
// scenario's controller with its gains and options, otherwise that type with its default gains
// (the scenario's gains belong to its own controller). Throws InputError: an unknown type, a bad
// gain, an expression that does not compile; an unknown type is reported at `where` (the
// command line's --controller by default; the Python module names its own argument).
std::unique_ptr<Simulator> make_simulator(const Scenario& scenario, const std::string& controller_type = "",
                                          const SourceLocation& where = {"command line", 0, "--controller"},
                                          const ControllerWrap& wrap = {});

// The scenario's controller, built as make_simulator builds it (its gains and options checked;
// InputError at their locations). With a Scenario from the loader, which compiled every
// expression to check it, this is all that building the simulator could still reject.
std::unique_ptr<ArmController> make_scenario_controller(const Scenario& scenario);

// The scenario's controller as the factory resolves it (ControllerContext::resolved): every gain
// per joint and every option, given or default. make_simulator(scenario, resolved_controller(s))
// runs the same controller as make_simulator(s) (what `simulate --from` relies on).
ControllerSpec resolved_controller(const Scenario& scenario);

// A ready simulator for the scenario with `controller` (type, preset, gains, options) instead of
// the scenario's own controller (a study's or a campaign's controller entry). Throws InputError
// like the above, at the spec's locations.
std::unique_ptr<Simulator> make_simulator(const Scenario& scenario, const ControllerSpec& controller);

}  // namespace mrm
