# Benchmark arm ur5 (docs/benchmark.md, "The suite"): the UR5 (models/ur5.yaml) tracking the smooth
# trajectory of scenarios/ur5_fault.yaml with the paper's motor-side disturbance, 2 s. No fault
# here: each fault class's campaign file sets `faults` and draws its numbers. `parameters` as in
# arms/mrm3.yaml.
robot: ../../models/ur5.yaml
parameters: { A: 0.3, B: 0.2, F: 1.5 }
simulation: { duration: 2.0, control_period: 1.0e-4, integrator: rk4, substeps: 1 }
reference:                # rad; starts at q = 0 at rest
  q: ["0.6*sin(0.8*t)",
      "-0.4*sin(0.6*t)",
      "0.5*sin(0.7*t)",
      "0.5*(cos(0.9*t) - 1)",
      "0.6*sin(1.1*t)",
      "0.8*sin(1.3*t)"]
disturbance:
  side: motor
  torque: ["A*sin(t)", "A*sin(t) - B*cos(t)^2", "A*sin(t)^2 - B*cos(t)",
           "A*sin(t)", "A*sin(t) - B*cos(t)^2", "A*sin(t)^2 - B*cos(t)"]
controller: { type: nn_itsmc }
output: { every: 100 }
