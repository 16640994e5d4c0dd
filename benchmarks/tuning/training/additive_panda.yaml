# The tuning's training episodes for class "additive" on panda (benchmarks/tuning/panda.yaml): the suite's campaign
# (benchmarks/campaigns/additive/panda.yaml) with its distributions, another seed and 2 episodes; the tuner
# runs its own candidates (`controllers` is not used). The suite's draws are never tuned on.
base: ../../arms/panda.yaml
controllers: [nn_itsmc, pid_smc, nftsmc, pd_jtf]
episodes: 2
seed: 51201
grid:
  faults: [[{type: additive, joint: 1, at: 0.8, domain: acceleration, expr: "F*sin(theta)"}]]
vary:
  faults[0].joint: { choice: [1, 2, 3, 4, 5, 6, 7] }
  faults[0].at: { uniform: [0.5, 1.0] }                 # s
  parameters.F: { uniform: [0.5, 3.0] }                 # rad/s^2: phi = F sin(theta) (paper Eq. 2: 1.5)
  parameters.A: { uniform: [0.1, 0.4] }                 # N m, motor side: disturbance amplitude (the paper: 0.3)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
