robot: mrm3
simulation:
  duration: 20.0          # s
  control_period: 1.0e-4  # s (10 kHz), zero-order hold
  integrator: rk4
  substeps: 1
reference:                # Eq. (33), rad; derivatives computed
  q: ["0.6*sin(1.5*t) + 0.5*sin(0.5*t)",
      "0.5*sin(0.4*t) + 0.5*(cos(2*t) - 1)",
      "0.6*sin(2*t) - 0.4*sin(t)"]
disturbance:              # tau_d of the paper, read as N m at the JOINT (sensitivity variant)
  side: joint
  torque: ["0.3*sin(t)",
           "0.3*sin(t) - 0.2*cos(t)^2",
           "0.3*sin(t)^2 - 0.2*cos(t)"]
controller:
  type: nn_itsmc          # engineered defaults (`preset: paper`: the paper's); `--controller pid_smc|nftsmc` for the baselines
output:
  every: 10               # one row per ms
faults:
  - {type: additive, joint: 1, at: 6.0, domain: acceleration, expr: "1.5*sin(theta)"}   # phi_1, rad/s^2
  - {type: additive, joint: 2, at: 10.0, domain: acceleration, expr: "0.35*tau"}        # phi_2, tau after saturation
