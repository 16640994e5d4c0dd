# SENSITIVITY VARIANT of paper_no_fault.yaml: nftsmc with its switching gain k raised from the paper's 20 to 150 rad/s^2 (the default is 117),
# so that the sliding condition holds against the paper's disturbance read on the motor side
# (docs/reproduction.md). Not the paper's gain.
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
disturbance:              # tau_d of the paper, motor side as Eq. (2) writes tau_id, N m
  side: motor
  torque: ["0.3*sin(t)",
           "0.3*sin(t) - 0.2*cos(t)^2",
           "0.3*sin(t)^2 - 0.2*cos(t)"]
controller:
  type: nftsmc
  gains: {k: 150}       # rad/s^2: above the switching bound, at most 97.5 on mrm3 (disturbance 1/3 N m motor side = 95.7, plus friction; docs/controllers.md)
output:
  every: 10               # one row per ms
