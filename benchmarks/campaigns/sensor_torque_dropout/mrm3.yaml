# Benchmark fault class "sensor_torque_dropout" on mrm3 (docs/benchmark.md, "The suite"): one module's joint torque sensor freezes at its reading at the onset (a hung or disconnected sensor).
# The fault is a one-point grid on `faults` (the class's template), its numbers drawn by `vary`;
# `controllers` are the shipped laws with their default gains (the reference rows; mrm-ftc benchmark
# replaces them by the submitted controller, on the same draws).
base: ../../arms/mrm3.yaml
controllers: [nn_itsmc, pid_smc, nftsmc, pd_jtf]
episodes: 20
seed: 1010
grid:
  faults: [[{type: sensor_dropout, joint: 1, at: 0.8, signal: tau_s}]]
vary:
  faults[0].joint: { choice: [1, 2, 3] }
  faults[0].at: { uniform: [0.5, 1.0] }                 # s
  parameters.A: { uniform: [0.1, 0.4] }                 # N m, motor side: disturbance amplitude (the paper: 0.3)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
