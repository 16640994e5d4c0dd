# Benchmark fault class "sensor_torque_bias" on panda (docs/benchmark.md, "The suite"): one module's joint torque sensor reads with a constant offset (a zero shift); the controller sees it, the plant and the measures do not.
# The fault is a one-point grid on `faults` (the class's template), its numbers drawn by `vary`;
# `controllers` are the shipped laws with their default gains (the reference rows; mrm-ftc benchmark
# replaces them by the submitted controller, on the same draws).
base: ../../arms/panda.yaml
controllers: [nn_itsmc, pid_smc, nftsmc, pd_jtf]
episodes: 12
seed: 1209
grid:
  faults: [[{type: sensor_bias, joint: 1, at: 0.8, signal: tau_s, value: 1.0}]]
vary:
  faults[0].joint: { choice: [1, 2, 3, 4, 5, 6, 7] }
  faults[0].at: { uniform: [0.5, 1.0] }                 # s
  faults[0].value: { uniform: [-2.0, 2.0] }             # N m, joint side, added to the torque reading
  parameters.A: { uniform: [0.1, 0.4] }                 # N m, motor side: disturbance amplitude (the paper: 0.3)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
