robot: ur5
simulation:
  duration: 10.0          # s
  control_period: 1.0e-4  # s (10 kHz), zero-order hold
  integrator: rk4
  substeps: 1
reference:                # rad; starts at q = 0 (the arm stretched out horizontally) at rest
  q: ["0.6*sin(0.8*t)",
      "-0.4*sin(0.6*t)",
      "0.5*sin(0.7*t)",
      "0.5*(cos(0.9*t) - 1)",
      "0.6*sin(1.1*t)",
      "0.8*sin(1.3*t)"]
disturbance:              # the paper's tau_d (Eq. 33 study, motor side, N m), its three
  side: motor              # expressions repeated over the joints
  torque: ["0.3*sin(t)",
           "0.3*sin(t) - 0.2*cos(t)^2",
           "0.3*sin(t)^2 - 0.2*cos(t)",
           "0.3*sin(t)",
           "0.3*sin(t) - 0.2*cos(t)^2",
           "0.3*sin(t)^2 - 0.2*cos(t)"]
controller:
  type: nn_itsmc          # default gains; `--controller pid_smc|nftsmc` for the baselines
output:
  every: 10               # one row per ms
faults:
  - {type: additive, joint: 2, at: 4.0, domain: acceleration, expr: "1.5*sin(theta)"}   # rad/s^2
  - {type: additive, joint: 5, at: 6.0, domain: acceleration, expr: "0.35*tau"}         # tau after saturation
