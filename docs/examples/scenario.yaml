robot: mrm3
simulation: { duration: 0.5, control_period: 1.0e-4, integrator: rk4, substeps: 1 }
initial_state: { q: [0.1, -0.2, 0.3], dq: [0, 0, 0] }
reference: { q: ["0.5*sin(t)", "0.3*sin(t)", "0.2*cos(t)"] }
disturbance: { side: motor, torque: ["0.01*sin(5*t)", "0", "0"] }
faults:
  - { type: loss_of_effectiveness, joint: 2, at: 0.25, fraction: 0.3 }
sensors: { noise: { q: 1.0e-4 }, seed: 7 }
controller:
  type: nn_itsmc
  gains: { lambda: 10, k1: [15, 12, 10] }
  options: { observer: true }
output: { every: 10 }
