// Floating-point operations per closed-loop period, counted in software (flop_count.hpp): the
// roofline figure of docs/performance.md ("Roofline of a closed-loop period", bench/roofline.sh).
//
// Usage: roofline_count SCENARIO [--duration S] [--controllers a,b,...]
// Runs the scenario in the simulator's step mode (the library's plant, sensors and reference) with
// each listed decentralized controller (default: the scenario's own), its laws built from the
// factory's gain resolution (nn_itsmc_setup, ...). Every period it computes each joint's command
// twice, with Law<double> and with Law<flops::Counted>, and one RK4 step twice, the simulator's
// (plant_step) and CountedPlant's (flop_count_plant.hpp) from the same state; any bit of
// difference stops the program with exit code 1 (the count would not be of the real code path).
// Prints one JSON object: per controller, the per-period means of every stage's counts.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flop_count.hpp"
#include "flop_count_plant.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/simulator.hpp"
#include "simulation/law_factories.hpp"

namespace {

using mrm::flops::Counted;
using mrm::flops::Counts;

nlohmann::json to_json(const Counts& c, double periods) {
  const auto per = [periods](std::uint64_t v) { return static_cast<double>(v) / periods; };
  return {{"flops", per(c.flops())}, {"add", per(c.add)},   {"sub", per(c.sub)},      {"mul", per(c.mul)},
          {"div", per(c.div)},       {"sqrt", per(c.sqrt)}, {"cmp", per(c.cmp)},      {"sin", per(c.sin)},
          {"cos", per(c.cos)},       {"exp", per(c.exp)},   {"tanh", per(c.tanh)},    {"pow", per(c.pow)},
          {"cbrt", per(c.cbrt)},     {"log", per(c.log)},   {"calls", per(c.calls())}};
}

template <class S>
mrm::BasicJointSignals<S> signals(const mrm::Simulator& sim, int i, double u_prev) {
  mrm::BasicJointSignals<S> s;
  s.t = sim.time();
  s.q = sim.measured_q()[i];
  s.dq = sim.measured_dq()[i];
  s.tau_s = sim.measured_tau_s()[i];
  if (sim.has_reference()) {
    s.q_ref = sim.q_ref()[i];
    s.dq_ref = sim.dq_ref()[i];
    s.ddq_ref = sim.ddq_ref()[i];
  }
  s.u_prev = u_prev;
  return s;
}

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "roofline_count: %s\n", what.c_str());
  std::exit(1);
}

// One run of the scenario with the decentralized law Law (setup: its per-joint gains and options).
template <template <class> class Law, class Setup>
nlohmann::json count_run(const mrm::Scenario& scenario, const std::string& type, const Setup& setup) {
  std::unique_ptr<mrm::Simulator> sim = mrm::make_simulator(scenario);
  const int n = sim->dof();
  std::vector<Law<double>> ld(static_cast<std::size_t>(n));
  std::vector<Law<Counted>> lc(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (ld[k].init(setup.gains[k], setup.options) || lc[k].init(setup.gains[k], setup.options))
      fail(type + ": the law refused the factory's gains");
  }
  sim->reset();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ld[k].reset(signals<double>(*sim, i, 0.0));
    lc[k].reset(signals<Counted>(*sim, i, 0.0));
  }
  mrm::flops::CountedPlant plant(sim->plant_model());
  Counts controller;
  const double dt = scenario.simulation.control_period;
  const long periods = std::lround(scenario.simulation.duration / dt);
  if (scenario.simulation.substeps != 1 || scenario.simulation.integrator != mrm::Integrator::rk4)
    fail("the scenario must integrate with rk4 and substeps: 1");
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), u_prev = u;
  long done = 0;
  for (long k = 0; k < periods; ++k) {
    for (int i = 0; i < n; ++i) {
      const auto j = static_cast<std::size_t>(i);
      double ud = 0.0;
      Counted uc = 0.0;
      const mrm::ControlStatus sd = ld[j].update(signals<double>(*sim, i, u_prev[i]), dt, ud);
      mrm::ControlStatus sc;
      {
        const mrm::flops::StageScope scope(controller);
        sc = lc[j].update(signals<Counted>(*sim, i, u_prev[i]), Counted(dt), uc);
      }
      if (sd != sc || !mrm::flops::same_bits(uc, ud))
        fail(type + ": the counted law's command differs from the double law's at period " + std::to_string(k));
      u[i] = ud;
    }
    mrm::PlantState x = sim->state();
    const double t = sim->time();
    const double h = static_cast<double>(k + 1) * dt - t;  // Simulator::integrate's substep length
    const bool ok = plant.step(x, t, h, u);
    if (sim->step(u) != mrm::PlantStatus::ok || !ok) break;  // diverged: count what ran
    for (int i = 0; i < n; ++i)
      if (!mrm::flops::same_bits(Counted(x.q[i]), sim->state().q[i]) ||
          !mrm::flops::same_bits(Counted(x.dq[i]), sim->state().dq[i]))
        fail(type + ": the counted RK4 step differs from plant_step at period " + std::to_string(k) + ", joint " +
             std::to_string(i + 1) + ": q " + std::to_string(x.q[i] - sim->state().q[i]) + ", dq " +
             std::to_string(x.dq[i] - sim->state().dq[i]));
    u_prev = u;
    ++done;
  }
  if (done == 0) fail(type + ": no period ran");
  const auto per = static_cast<double>(done);
  const mrm::flops::PlantCounts& pc = plant.counts();
  Counts plant_total = pc.total(), all = plant_total;
  all += controller;
  return {{"controller", type},
          {"periods", done},
          {"joints", n},
          {"rotor_coupling", sim->plant_model().model.rotor_coupling},
          {"stages",
           {{"sin_cos", to_json(pc.sin_cos, per)},
            {"friction", to_json(pc.friction, per)},
            {"aba_factor", to_json(pc.factor, per)},
            {"joint_force", to_json(pc.joint_force, per)},
            {"aba_solve", to_json(pc.solve, per)},
            {"sample_solve", to_json(pc.sample_solve, per)},
            {"rk4", to_json(pc.rk4, per)},
            {"controller", to_json(controller, per)}}},
          {"plant", to_json(plant_total, per)},
          {"rk4_step",
           [&] {
             Counts step;  // the RK4 step alone: without the sensor sample's solve
             step += pc.sin_cos, step += pc.friction, step += pc.factor, step += pc.joint_force;
             step += pc.solve, step += pc.rk4;
             return to_json(step, per);
           }()},
          {"period", to_json(all, per)}};
}

nlohmann::json count_controller(const mrm::Scenario& scenario, const std::string& type) {
  mrm::ControllerSpec spec;
  if (type == scenario.controller.type)
    spec = scenario.controller;
  else
    spec.type = type;
  const mrm::ControllerContext ctx{scenario.model, scenario.simulation.control_period, scenario.reference.given,
                                   scenario.parameters};
  if (type == "nn_itsmc") return count_run<mrm::NnItsmcJoint>(scenario, type, mrm::nn_itsmc_setup(spec, ctx));
  if (type == "pid_smc") return count_run<mrm::PidSmcJoint>(scenario, type, mrm::pid_smc_setup(spec, ctx));
  if (type == "nftsmc") return count_run<mrm::NftsmcJoint>(scenario, type, mrm::nftsmc_setup(spec, ctx));
  fail("controller " + type + ": only nn_itsmc, pid_smc and nftsmc are counted");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) fail("usage: roofline_count SCENARIO [--duration S] [--controllers a,b,...]");
  std::string path = argv[1], duration, list;
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--duration" && a + 1 < argc)
      duration = argv[++a];
    else if (arg == "--controllers" && a + 1 < argc)
      list = argv[++a];
    else
      fail("unknown argument " + arg);
  }
  try {
    std::vector<mrm::ScenarioOverride> overrides;
    if (!duration.empty()) overrides.push_back({"simulation.duration", duration, {"--duration", 0, ""}});
    const mrm::Scenario scenario = mrm::load_scenario_file(path, overrides);
    std::vector<std::string> types;
    if (list.empty()) types.push_back(scenario.controller.type);
    for (std::size_t b = 0; b < list.size();) {
      const std::size_t e = list.find(',', b);
      types.push_back(list.substr(b, e == std::string::npos ? std::string::npos : e - b));
      b = e == std::string::npos ? list.size() : e + 1;
    }
    nlohmann::json out{
        {"scenario", path}, {"duration_s", scenario.simulation.duration}, {"runs", nlohmann::json::array()}};
    for (const std::string& t : types) out["runs"].push_back(count_controller(scenario, t));
    std::printf("%s\n", out.dump(1).c_str());
  } catch (const std::exception& e) {
    fail(e.what());
  }
  return 0;
}
