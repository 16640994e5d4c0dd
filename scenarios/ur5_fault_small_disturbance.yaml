# As ur5_fault.yaml with a disturbance at most a sixth of its (docs/arms.md gives what each
# controller reaches with both).
# The paper's decentralized controllers on a 6-joint arm: the UR5 (models/ur5.yaml, from its
# published URDF) tracking a smooth trajectory with a motor-side disturbance and two faults of the
# paper's kinds (Eq. 2: acceleration-domain fault functions added to the joint acceleration).
# Run: mrm-ftc simulate scenarios/ur5_fault_small_disturbance.yaml --out out/ur5 [--controller pid_smc|nftsmc|...]
# The controllers run with their default gains (chosen for the paper's study on mrm3); what that
# gives on this arm is measured in docs/arms.md.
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
disturbance:              # motor side, N m: at most a sixth of the paper's (scenarios/ur5_fault.yaml)
  side: motor
  torque: ["0.05*sin(t)", "0.05*sin(t) - 0.03*cos(t)^2", "0.04*sin(t)^2 - 0.03*cos(t)",
           "0.02*sin(2*t)", "0.02*cos(t)", "0.01*sin(3*t)"]
controller:
  type: nn_itsmc          # default gains; `--controller pid_smc|nftsmc` for the baselines
output:
  every: 10               # one row per ms
faults:
  - {type: additive, joint: 2, at: 4.0, domain: acceleration, expr: "1.5*sin(theta)"}   # rad/s^2
  - {type: additive, joint: 5, at: 6.0, domain: acceleration, expr: "0.35*tau"}         # tau after saturation
