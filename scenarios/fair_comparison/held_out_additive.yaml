# Fair comparison (docs/fair_comparison.md), fault class "additive": the held-out verdict: the training campaign's base and distributions, another seed.
# `controllers`: each controller with its default gains and with the paper's (preset: paper); the
# tuner adds each tuned controller as NAME_tuned.
base: base_additive.yaml
controllers:
  - nn_itsmc
  - pid_smc
  - nftsmc
  - { name: nn_itsmc_paper, type: nn_itsmc, preset: paper }
  - { name: pid_smc_paper, type: pid_smc, preset: paper }
  - { name: nftsmc_paper, type: nftsmc, preset: paper }
episodes: 40
seed: 203
vary:
  parameters.F1: { uniform: [0.5, 3.0] }                # rad/s^2: phi_1 = F1 sin(theta) on joint 1 (paper 1.5)
  parameters.F2: { uniform: [0.1, 0.6] }                # rad/s^2 per N m: phi_2 = F2 tau on joint 2 (paper 0.35)
  faults[0].at: { uniform: [0.2, 1.0] }                 # s
  faults[1].at: { uniform: [0.6, 1.5] }                 # s
  parameters.A: { uniform: [0.1, 0.4] }                  # N m, motor side (the paper: 0.3)
  robot.modules[2].link.mass: { uniform: [0.6, 1.2] }   # kg: payload on the last link (nominal 0.8)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
