robot: robots/mrm3_viscous.yaml
simulation:
  duration: 0.01
  control_period: 1.0e-4
faults:
  - type: failure
    joint: 4
    at: 0.005
controller:
  type: open_loop
  torque: ["0.05*sin(3*t)", "0", "0"]
