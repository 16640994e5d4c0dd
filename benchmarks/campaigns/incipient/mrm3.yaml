# Benchmark fault class "incipient" on mrm3 (docs/benchmark.md, "The suite"): a loss of effectiveness ramping in linearly (a worn gear).
# The fault is a one-point grid on `faults` (the class's template), its numbers drawn by `vary`;
# `controllers` are the shipped laws with their default gains (the reference rows; mrm-ftc benchmark
# replaces them by the submitted controller, on the same draws).
base: ../../arms/mrm3.yaml
controllers: [nn_itsmc, pid_smc, nftsmc, pd_jtf]
episodes: 20
seed: 1004
grid:
  faults: [[{type: loss_of_effectiveness, joint: 1, at: 0.8, fraction: 0.5, ramp: 0.5}]]
vary:
  faults[0].joint: { choice: [1, 2, 3] }
  faults[0].at: { uniform: [0.5, 1.0] }                 # s
  faults[0].fraction: { uniform: [0.3, 0.9] }           # lost fraction at full size
  faults[0].ramp: { uniform: [0.2, 0.8] }               # s from the onset to full size
  parameters.A: { uniform: [0.1, 0.4] }                 # N m, motor side: disturbance amplitude (the paper: 0.3)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
