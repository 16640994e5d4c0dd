robot: robots/does_not_exist.yaml
simulation:
  duration: 0.01
  control_period: 1.0e-4
controller:
  type: open_loop
  torque: ["0.05*sin(3*t)", "0", "0"]
