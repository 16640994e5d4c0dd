# The plugin example's base scenario: the shipped mrm3 arm following the paper's reference (Eq. 33)
# for 0.5 s with a motor-side disturbance and one actuator fault that the campaign draws.
robot: mrm3
parameters: { A: 0.3 }
simulation: { duration: 0.5, control_period: 1.0e-4, integrator: rk4, substeps: 1 }
reference:
  q: ["0.6*sin(1.5*t) + 0.5*sin(0.5*t)",
      "0.5*sin(0.4*t) + 0.5*(cos(2*t) - 1)",
      "0.6*sin(2*t) - 0.4*sin(t)"]
disturbance:
  side: motor
  torque: ["A*sin(t)", "A*sin(t) - 0.2*cos(t)^2", "A*sin(t)^2 - 0.2*cos(t)"]
faults:
  - { type: loss_of_effectiveness, joint: 2, at: 0.2, fraction: 0.5 }
controller: { type: pd_jtf }
