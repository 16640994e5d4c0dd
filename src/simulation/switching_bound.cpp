#include "mrm/simulation/switching_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mrm/multibody/dynamics.hpp"
#include "mrm/plant/expression.hpp"
#include "mrm/simulation/reference.hpp"

namespace mrm {

std::vector<SwitchingBound> switching_bounds(const Scenario& scenario, double step) {
  if (!scenario.reference.given) throw std::invalid_argument("switching_bounds: the scenario has no reference");
  if (!(step > 0.0)) throw std::invalid_argument("switching_bounds: step must be > 0");
  const Model& model = scenario.model;
  const int n = model.dof();
  const Reference reference(scenario.reference, n, scenario.parameters);
  std::vector<Expression> disturbance;
  const std::vector<std::string> variables = plant_expression_variables(n);
  if (scenario.disturbance.given)
    for (const std::string& text : scenario.disturbance.torque)
      disturbance.emplace_back(text, variables, scenario.disturbance.where, scenario.parameters);
  const bool joint_side = scenario.disturbance.side == DisturbanceSide::joint;

  std::vector<SwitchingBound> bounds(static_cast<std::size_t>(n));
  for (auto& b : bounds) b.authority = std::numeric_limits<double>::infinity();
  std::vector<double> max_speed(static_cast<std::size_t>(n), 0.0);
  DynamicsData data(model);
  Eigen::VectorXd q(n), dq(n), ddq(n), tau_s(n);
  const long samples = static_cast<long>(std::floor(scenario.simulation.duration / step + 1e-9));
  for (long k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) * step;
    reference.evaluate(t, q, dq, ddq);
    forward_kinematics(model, data, q);
    rnea(model, data, dq, ddq, 1.0, tau_s);  // link side, joint N m: M ddq + C dq + G
    crba(model, data);                       // data.M: M_ii, the link inertia joint i moves
    for (int i = 0; i < n; ++i) {
      const JointModule& m = model.modules[static_cast<std::size_t>(i)];
      const double J = m.rotor_inertia * m.gear_ratio;  // B^-1, kg m^2
      SwitchingBound& b = bounds[static_cast<std::size_t>(i)];
      max_speed[static_cast<std::size_t>(i)] = std::max(max_speed[static_cast<std::size_t>(i)], std::abs(dq[i]));
      if (model.rotor_coupling)
        b.coupling = std::max(b.coupling, std::abs(rotor_coupling_acceleration(data, i, ddq, dq)) / m.gear_ratio);
      if (!disturbance.empty()) {
        Expression& e = disturbance[static_cast<std::size_t>(i)];
        e.set(0, t);
        e.set(1, q[i]);
        e.set(2, dq[i]);
        for (int j = 0; j < n; ++j) {
          e.set(4 + j, q[j]);
          e.set(4 + n + j, dq[j]);
        }
        for (double tau : {m.rated_torque_min, 0.0, m.rated_torque_max}) {
          e.set(3, tau);
          const double d = std::abs(e.eval()) / (joint_side ? m.gear_ratio : 1.0);  // motor side, N m
          b.disturbance = std::max(b.disturbance, d / J);
        }
      }
      const double u0 = tau_s[i] / m.gear_ratio + J * ddq[i];                // motor side, N m
      const double held = (data.M(i, i) + J * m.gear_ratio) / m.gear_ratio;  // N m per rad/s^2 of a held k
      b.authority = std::min(b.authority, std::min(m.rated_torque_max - u0, u0 - m.rated_torque_min) / held);
    }
  }
  for (int i = 0; i < n; ++i) {
    const JointModule& m = model.modules[static_cast<std::size_t>(i)];
    const Friction& f = m.friction;
    bounds[static_cast<std::size_t>(i)].friction =
        (f.viscous * max_speed[static_cast<std::size_t>(i)] + f.coulomb + f.stribeck) /
        (m.rotor_inertia * m.gear_ratio);
  }
  return bounds;
}

}  // namespace mrm
