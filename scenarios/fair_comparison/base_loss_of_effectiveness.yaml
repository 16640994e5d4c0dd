# Fair comparison (docs/fair_comparison.md), fault class "loss_of_effectiveness": base_no_fault.yaml
# with one actuator losing a fraction of its torque (the campaign files draw joint, onset, fraction).
robot: ../../models/mrm3.yaml
parameters: { A: 0.3, B: 0.2 }
simulation: { duration: 2.0, control_period: 1.0e-4, integrator: rk4, substeps: 1 }
reference:
  q: ["0.6*sin(1.5*t) + 0.5*sin(0.5*t)",
      "0.5*sin(0.4*t) + 0.5*(cos(2*t) - 1)",
      "0.6*sin(2*t) - 0.4*sin(t)"]
disturbance:
  side: motor
  torque: ["A*sin(t)", "A*sin(t) - B*cos(t)^2", "A*sin(t)^2 - B*cos(t)"]
faults:                 # the campaign files draw the joint, onset and lost fraction
  - { type: loss_of_effectiveness, joint: 2, at: 1.0, fraction: 0.3 }
controller: { type: nn_itsmc }
output: { every: 100 }
