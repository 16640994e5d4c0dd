# The tuning's training episodes for class "loss_of_effectiveness" on panda (benchmarks/tuning/panda.yaml): the suite's campaign
# (benchmarks/campaigns/loss_of_effectiveness/panda.yaml) with its distributions, another seed and 2 episodes; the tuner
# runs its own candidates (`controllers` is not used). The suite's draws are never tuned on.
base: ../../arms/panda.yaml
controllers: [nn_itsmc, pid_smc, nftsmc, pd_jtf]
episodes: 2
seed: 51202
grid:
  faults: [[{type: loss_of_effectiveness, joint: 1, at: 0.8, fraction: 0.5}]]
vary:
  faults[0].joint: { choice: [1, 2, 3, 4, 5, 6, 7] }
  faults[0].at: { uniform: [0.5, 1.0] }                 # s
  faults[0].fraction: { uniform: [0.2, 0.8] }           # lost fraction of the applied torque
  parameters.A: { uniform: [0.1, 0.4] }                 # N m, motor side: disturbance amplitude (the paper: 0.3)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
