# A small campaign with a controller from outside the library (docs/benchmark.md): the example
# plugin (pd_torque_feedback.c, the pd_jtf law written in C) beside the built-in pd_jtf on the same
# draws. The library path is relative to this file (here: the release preset's build directory).
#   mrm-ftc campaign examples/plugins/campaign.yaml --out /tmp/plugin_campaign
base: base.yaml
controllers:
  - { name: pd_jtf, type: pd_jtf, gains: { kp: 400, kd: 40 } }
  - name: pd_tf
    type: plugin
    library: ../../build/plugins/libmrm_example_pd_torque_feedback.so
    gains: { kp: 400, kd: 40 }
episodes: 4
seed: 7
vary:
  faults[0].at: { uniform: [0.1, 0.3] }
  faults[0].fraction: { uniform: [0.2, 0.8] }
  parameters.A: { uniform: [0.1, 0.4] }
