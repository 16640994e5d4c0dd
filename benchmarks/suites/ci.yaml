# The ci benchmark suite (docs/benchmark.md, "The suite"): every fault class on mrm3 and one on the
# UR5, with the first 4 episodes of the standard suite's campaigns (the same draws), so that CI
# checks the command and the committed reference rows in well under a minute.
reference: ../reference/ci
tuned: [nn_itsmc, pid_smc, nftsmc, pd_jtf]
tuned_dir: ../tuned
entries:
  - { class: additive, arm: mrm3, campaign: ../campaigns/additive/mrm3.yaml, episodes: 4 }
  - { class: loss_of_effectiveness, arm: mrm3, campaign: ../campaigns/loss_of_effectiveness/mrm3.yaml, episodes: 4 }
  - { class: bias, arm: mrm3, campaign: ../campaigns/bias/mrm3.yaml, episodes: 4 }
  - { class: incipient, arm: mrm3, campaign: ../campaigns/incipient/mrm3.yaml, episodes: 4 }
  - { class: torque_limits, arm: mrm3, campaign: ../campaigns/torque_limits/mrm3.yaml, episodes: 4 }
  - { class: failure, arm: mrm3, campaign: ../campaigns/failure/mrm3.yaml, episodes: 4 }
  - { class: stuck, arm: mrm3, campaign: ../campaigns/stuck/mrm3.yaml, episodes: 4 }
  - { class: intermittent, arm: mrm3, campaign: ../campaigns/intermittent/mrm3.yaml, episodes: 4 }
  - { class: sensor_torque_bias, arm: mrm3, campaign: ../campaigns/sensor_torque_bias/mrm3.yaml, episodes: 4 }
  - { class: sensor_torque_dropout, arm: mrm3, campaign: ../campaigns/sensor_torque_dropout/mrm3.yaml, episodes: 4 }
  - { class: sensor_encoder_offset, arm: mrm3, campaign: ../campaigns/sensor_encoder_offset/mrm3.yaml, episodes: 4 }
  - { class: loss_of_effectiveness, arm: ur5, campaign: ../campaigns/loss_of_effectiveness/ur5.yaml, episodes: 2 }
