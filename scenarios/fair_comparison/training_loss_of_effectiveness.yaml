# Fair comparison (docs/fair_comparison.md), fault class "loss_of_effectiveness": the tuner's training episodes.
# `controllers` are the defaults (not used by the tuner, which runs its own candidates).
base: base_loss_of_effectiveness.yaml
controllers: [nn_itsmc, pid_smc, nftsmc]
episodes: 3
seed: 102
vary:
  faults[0].joint: { choice: [1, 2, 3] }
  faults[0].at: { uniform: [0.2, 1.5] }                 # s
  faults[0].fraction: { uniform: [0.0, 0.6] }           # lost fraction of the torque
  parameters.A: { uniform: [0.1, 0.4] }                  # N m, motor side (the paper: 0.3)
  robot.modules[2].link.mass: { uniform: [0.6, 1.2] }   # kg: payload on the last link (nominal 0.8)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
