#pragma once
// One way to build a run: every caller (the CLI's simulate and reproduce, studies, campaigns,
// examples, tests) turns a scenario into a simulator here, so that they all run the same thing.
#include <memory>
#include <string>

#include "mrm/scenario.hpp"
#include "mrm/simulator.hpp"

namespace mrm {

// A ready simulator for the scenario; controller_type empty (or the scenario's own type) = the
// scenario's controller with its gains and options, otherwise that type with its default gains
// (the scenario's gains belong to its own controller). Throws InputError: an unknown type, a bad
// gain, an expression that does not compile.
std::unique_ptr<Simulator> make_simulator(const Scenario& scenario, const std::string& controller_type = "");

}  // namespace mrm
