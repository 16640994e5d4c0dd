# Fair comparison (docs/fair_comparison.md), fault class "additive": base_no_fault.yaml with the
# paper's two acceleration-domain fault functions (Eq. 2), their sizes F1, F2 and onsets drawn by
# the campaign files.
robot: ../../models/mrm3.yaml
parameters: { A: 0.3, B: 0.2, F1: 1.5, F2: 0.35 }
simulation: { duration: 2.0, control_period: 1.0e-4, integrator: rk4, substeps: 1 }
reference:
  q: ["0.6*sin(1.5*t) + 0.5*sin(0.5*t)",
      "0.5*sin(0.4*t) + 0.5*(cos(2*t) - 1)",
      "0.6*sin(2*t) - 0.4*sin(t)"]
disturbance:
  side: motor
  torque: ["A*sin(t)", "A*sin(t) - B*cos(t)^2", "A*sin(t)^2 - B*cos(t)"]
faults:                 # phi_1 = F1 sin(theta) (rad/s^2), phi_2 = F2 tau (tau after saturation)
  - { type: additive, joint: 1, at: 0.6, domain: acceleration, expr: "F1*sin(theta)" }
  - { type: additive, joint: 2, at: 1.0, domain: acceleration, expr: "F2*tau" }
controller: { type: nn_itsmc }
output: { every: 100 }
