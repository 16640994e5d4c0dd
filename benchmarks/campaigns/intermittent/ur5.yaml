# Benchmark fault class "intermittent" on ur5 (docs/benchmark.md, "The suite"): one actuator loses a fraction of its torque on and off (a loose connector): on for duty x period of each period.
# The fault is a one-point grid on `faults` (the class's template), its numbers drawn by `vary`;
# `controllers` are the shipped laws with their default gains (the reference rows; mrm-ftc benchmark
# replaces them by the submitted controller, on the same draws).
base: ../../arms/ur5.yaml
controllers: [nn_itsmc, pid_smc, nftsmc, pd_jtf]
episodes: 12
seed: 1108
grid:
  faults: [[{type: loss_of_effectiveness, joint: 1, at: 0.8, fraction: 0.5, period: 0.2, duty: 0.5}]]
vary:
  faults[0].joint: { choice: [1, 2, 3, 4, 5, 6] }
  faults[0].at: { uniform: [0.5, 1.0] }                 # s
  faults[0].fraction: { uniform: [0.2, 0.8] }           # lost fraction while on
  faults[0].period: { uniform: [0.1, 0.4] }             # s
  faults[0].duty: { uniform: [0.3, 0.7] }               # share of each period the fault is on
  parameters.A: { uniform: [0.1, 0.4] }                 # N m, motor side: disturbance amplitude (the paper: 0.3)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
