robot: robots/mrm3_viscous.yaml   # relative to this file; or the name of a model the project ships
simulation:
  duration: 0.5                   # s
  control_period: 1.0e-4          # s; commands are held (zero-order hold) over each period
  integrator: rk4
  substeps: 1                     # plant integration steps per control period
initial_state:
  q:  [0.1, -0.2, 0.3]            # rad
  dq: [0.0, 0.0, 0.0]             # rad/s
controller:
  type: open_loop
  torque: ["0.05*sin(3*t)", "0.08*sin(2*t+1.5708)", "0.03*sin(5*t+0.5)"]   # motor side, N m
output:
  every: 10                       # write one row every 10 control periods (t = 0 included)
