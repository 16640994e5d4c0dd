# Benchmark fault class "torque_limits" on mrm3 (docs/benchmark.md, "The suite"): the true saturation limits of one actuator shrink (the controller is not told).
# The fault is a one-point grid on `faults` (the class's template), its numbers drawn by `vary`;
# `controllers` are the shipped laws with their default gains (the reference rows; mrm-ftc benchmark
# replaces them by the submitted controller, on the same draws).
base: ../../arms/mrm3.yaml
controllers: [nn_itsmc, pid_smc, nftsmc, pd_jtf]
episodes: 20
seed: 1005
grid:
  faults: [[{type: torque_limits, joint: 1, at: 0.8, limits: [-0.2, 0.2]}]]
vary:
  faults[0].joint: { choice: [1, 2, 3] }
  faults[0].at: { uniform: [0.5, 1.0] }                 # s
  faults[0].limits: { choice: [[-0.3, 0.3], [-0.2, 0.2], [-0.1, 0.1]] }   # N m, motor side: the new true limits
  parameters.A: { uniform: [0.1, 0.4] }                 # N m, motor side: disturbance amplitude (the paper: 0.3)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
