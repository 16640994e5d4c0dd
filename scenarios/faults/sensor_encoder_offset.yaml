# Fault class "encoder offset" (docs/benchmark.md, "Fault classes"): joint 2's encoder reads 0.01 rad too much from 2 s on (a slipped encoder).
# The paper's tracking task on the shipped mrm3 (reference Eq. 33, disturbance tau_d), 4 s with
# the fault at 2 s: a small case for the benchmark suite. Run: mrm-ftc simulate THIS --out DIR
robot: mrm3
simulation:
  duration: 4.0           # s
  control_period: 1.0e-4  # s (10 kHz), zero-order hold
reference:                # Eq. (33), rad; derivatives computed
  q: ["0.6*sin(1.5*t) + 0.5*sin(0.5*t)",
      "0.5*sin(0.4*t) + 0.5*(cos(2*t) - 1)",
      "0.6*sin(2*t) - 0.4*sin(t)"]
disturbance:              # motor side, N m
  side: motor
  torque: ["0.3*sin(t)",
           "0.3*sin(t) - 0.2*cos(t)^2",
           "0.3*sin(t)^2 - 0.2*cos(t)"]
controller:
  type: nn_itsmc
output:
  every: 10               # one row per ms
faults:
  - {type: sensor_bias, joint: 2, at: 2.0, signal: q, value: 0.01}
