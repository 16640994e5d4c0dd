# Benchmark fault class "additive" on mrm3 (docs/benchmark.md, "The suite"): an acceleration-domain fault function phi = F sin(theta) (paper Eq. 2) on one joint.
# The fault is a one-point grid on `faults` (the class's template), its numbers drawn by `vary`;
# `controllers` are the shipped laws with their default gains (the reference rows; mrm-ftc benchmark
# replaces them by the submitted controller, on the same draws).
base: ../../arms/mrm3.yaml
controllers: [nn_itsmc, pid_smc, nftsmc, pd_jtf]
episodes: 20
seed: 1001
grid:
  faults: [[{type: additive, joint: 1, at: 0.8, domain: acceleration, expr: "F*sin(theta)"}]]
vary:
  faults[0].joint: { choice: [1, 2, 3] }
  faults[0].at: { uniform: [0.5, 1.0] }                 # s
  parameters.F: { uniform: [0.5, 3.0] }                 # rad/s^2: phi = F sin(theta) (paper Eq. 2: 1.5)
  parameters.A: { uniform: [0.1, 0.4] }                 # N m, motor side: disturbance amplitude (the paper: 0.3)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
