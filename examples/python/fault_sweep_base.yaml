# The base scenario of fault_sweep.yaml: the paper's arm, reference and motor-side disturbance
# (scenarios/paper_no_fault.yaml), 3 s, and one loss-of-effectiveness fault on joint 2 at 1 s
# whose fraction the campaign sweeps.
robot: mrm3
simulation: { duration: 3.0, control_period: 1.0e-4, integrator: rk4, substeps: 1 }   # s
reference:                # Eq. (33), rad
  q: ["0.6*sin(1.5*t) + 0.5*sin(0.5*t)",
      "0.5*sin(0.4*t) + 0.5*(cos(2*t) - 1)",
      "0.6*sin(2*t) - 0.4*sin(t)"]
disturbance:              # N m, motor side
  side: motor
  torque: ["0.3*sin(t)", "0.3*sin(t) - 0.2*cos(t)^2", "0.3*sin(t)^2 - 0.2*cos(t)"]
faults:
  - { type: loss_of_effectiveness, joint: 2, at: 1.0, fraction: 0.0 }   # fraction of joint 2's torque lost
controller: { type: nn_itsmc }
output: { every: 10 }
