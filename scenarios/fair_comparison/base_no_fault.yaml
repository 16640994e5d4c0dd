# Fair comparison (docs/fair_comparison.md), fault class "no_fault": the paper's study (Eq. 33
# reference, Eq. 2 motor-side disturbance) on the shipped arm mrm3, shortened to 2 s. `parameters`
# are named constants the campaign files draw (A, B: disturbance amplitudes, N m, motor side).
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
controller: { type: nn_itsmc }
output: { every: 100 }
