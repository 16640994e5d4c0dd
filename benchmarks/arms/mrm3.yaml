# Benchmark arm mrm3 (docs/benchmark.md, "The suite"): the paper's study (Eq. 33 reference, Eq. 2
# motor-side disturbance) on the shipped 3-module arm, 2 s. No fault here: each fault class's
# campaign file (benchmarks/campaigns/CLASS/mrm3.yaml) sets `faults` and draws its numbers.
# `parameters`: named constants the campaigns draw (A, B: disturbance amplitudes, N m, motor side;
# F: an additive fault's size, rad/s^2).
robot: ../../models/mrm3.yaml
parameters: { A: 0.3, B: 0.2, F: 1.5 }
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
