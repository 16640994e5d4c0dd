robot: robots/mrm3_viscous.yaml
simulation:
  duration: 0.01
  control_period: 1.0e-4
controller:
  type: open_loop
  torque: ["0", "0.1*sin(x)", "0"]
