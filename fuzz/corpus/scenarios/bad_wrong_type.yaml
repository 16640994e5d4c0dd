robot: robots/mrm3_viscous.yaml
simulation:
  duration: fast
controller:
  type: open_loop
  torque: ["0.05*sin(3*t)", "0", "0"]
