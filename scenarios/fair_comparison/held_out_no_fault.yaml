# Fair comparison (docs/fair_comparison.md), fault class "no_fault": the held-out verdict: the training campaign's base and distributions, another seed.
# `controllers`: each controller with its default gains and with the paper's (preset: paper); the
# tuner adds each tuned controller as NAME_tuned.
base: base_no_fault.yaml
controllers:
  - nn_itsmc
  - pid_smc
  - nftsmc
  - { name: nn_itsmc_paper, type: nn_itsmc, preset: paper }
  - { name: pid_smc_paper, type: pid_smc, preset: paper }
  - { name: nftsmc_paper, type: nftsmc, preset: paper }
episodes: 40
seed: 201
vary:
  parameters.A: { uniform: [0.1, 0.4] }                  # N m, motor side (the paper: 0.3)
  robot.modules[2].link.mass: { uniform: [0.6, 1.2] }   # kg: payload on the last link (nominal 0.8)
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad, encoder noise
