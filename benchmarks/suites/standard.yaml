# The standard benchmark suite (docs/benchmark.md, "The suite"): every fault class on every arm.
# An entry is a fault class on an arm: its campaign file (base, seed, draws, episode count).
# Adding a fault class: add benchmarks/campaigns/CLASS/ARM.yaml and one line per arm here, then
# regenerate the reference rows (scripts/benchmark_reference.sh BUILD_DIR).
reference: ../reference/standard      # the committed reference rows of this suite
tuned: [nn_itsmc, pid_smc, nftsmc, pd_jtf]   # tuned_dir/ARM/NAME.yaml, run as NAME_tuned
tuned_dir: ../tuned
entries:
  - { class: additive, arm: mrm3, campaign: ../campaigns/additive/mrm3.yaml }
  - { class: additive, arm: ur5, campaign: ../campaigns/additive/ur5.yaml }
  - { class: additive, arm: panda, campaign: ../campaigns/additive/panda.yaml }
  - { class: loss_of_effectiveness, arm: mrm3, campaign: ../campaigns/loss_of_effectiveness/mrm3.yaml }
  - { class: loss_of_effectiveness, arm: ur5, campaign: ../campaigns/loss_of_effectiveness/ur5.yaml }
  - { class: loss_of_effectiveness, arm: panda, campaign: ../campaigns/loss_of_effectiveness/panda.yaml }
  - { class: bias, arm: mrm3, campaign: ../campaigns/bias/mrm3.yaml }
  - { class: bias, arm: ur5, campaign: ../campaigns/bias/ur5.yaml }
  - { class: bias, arm: panda, campaign: ../campaigns/bias/panda.yaml }
  - { class: incipient, arm: mrm3, campaign: ../campaigns/incipient/mrm3.yaml }
  - { class: incipient, arm: ur5, campaign: ../campaigns/incipient/ur5.yaml }
  - { class: incipient, arm: panda, campaign: ../campaigns/incipient/panda.yaml }
  - { class: torque_limits, arm: mrm3, campaign: ../campaigns/torque_limits/mrm3.yaml }
  - { class: torque_limits, arm: ur5, campaign: ../campaigns/torque_limits/ur5.yaml }
  - { class: torque_limits, arm: panda, campaign: ../campaigns/torque_limits/panda.yaml }
  - { class: failure, arm: mrm3, campaign: ../campaigns/failure/mrm3.yaml }
  - { class: failure, arm: ur5, campaign: ../campaigns/failure/ur5.yaml }
  - { class: failure, arm: panda, campaign: ../campaigns/failure/panda.yaml }
  - { class: stuck, arm: mrm3, campaign: ../campaigns/stuck/mrm3.yaml }
  - { class: stuck, arm: ur5, campaign: ../campaigns/stuck/ur5.yaml }
  - { class: stuck, arm: panda, campaign: ../campaigns/stuck/panda.yaml }
  - { class: intermittent, arm: mrm3, campaign: ../campaigns/intermittent/mrm3.yaml }
  - { class: intermittent, arm: ur5, campaign: ../campaigns/intermittent/ur5.yaml }
  - { class: intermittent, arm: panda, campaign: ../campaigns/intermittent/panda.yaml }
  - { class: sensor_torque_bias, arm: mrm3, campaign: ../campaigns/sensor_torque_bias/mrm3.yaml }
  - { class: sensor_torque_bias, arm: ur5, campaign: ../campaigns/sensor_torque_bias/ur5.yaml }
  - { class: sensor_torque_bias, arm: panda, campaign: ../campaigns/sensor_torque_bias/panda.yaml }
  - { class: sensor_torque_dropout, arm: mrm3, campaign: ../campaigns/sensor_torque_dropout/mrm3.yaml }
  - { class: sensor_torque_dropout, arm: ur5, campaign: ../campaigns/sensor_torque_dropout/ur5.yaml }
  - { class: sensor_torque_dropout, arm: panda, campaign: ../campaigns/sensor_torque_dropout/panda.yaml }
  - { class: sensor_encoder_offset, arm: mrm3, campaign: ../campaigns/sensor_encoder_offset/mrm3.yaml }
  - { class: sensor_encoder_offset, arm: ur5, campaign: ../campaigns/sensor_encoder_offset/ur5.yaml }
  - { class: sensor_encoder_offset, arm: panda, campaign: ../campaigns/sensor_encoder_offset/panda.yaml }
