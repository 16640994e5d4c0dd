# Benchmark arm panda (docs/benchmark.md, "The suite"): the Franka Emika Panda (models/panda.yaml)
# tracking the trajectory of scenarios/panda_fault.yaml about its ready pose with the paper's
# motor-side disturbance, 2 s. No fault here: each fault class's campaign file sets `faults` and
# draws its numbers. `parameters` as in arms/mrm3.yaml.
robot: ../../models/panda.yaml
parameters: { A: 0.3, B: 0.2, F: 1.5 }
simulation: { duration: 2.0, control_period: 1.0e-4, integrator: rk4, substeps: 1 }
reference:                # rad; the arm starts on it (at the ready pose, at rest)
  q: ["0.5*sin(0.8*t)",
      "-0.7854 + 0.3*sin(0.6*t)",
      "0.4*sin(0.7*t)",
      "-2.3562 + 0.4*(cos(0.9*t) - 1)",
      "0.5*sin(1.1*t)",
      "1.5708 + 0.4*sin(1.2*t)",
      "0.7854 + 0.6*sin(1.3*t)"]
disturbance:
  side: motor
  torque: ["A*sin(t)", "A*sin(t) - B*cos(t)^2", "A*sin(t)^2 - B*cos(t)",
           "A*sin(t)", "A*sin(t) - B*cos(t)^2", "A*sin(t)^2 - B*cos(t)", "A*sin(t)"]
controller: { type: nn_itsmc }
output: { every: 100 }
