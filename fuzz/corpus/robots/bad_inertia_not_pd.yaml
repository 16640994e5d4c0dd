name: inertia_not_pd
gravity: [0.0, 0.0, -9.81]
rotor_coupling: false
modules:
  - name: j1
    joint:    { axis: [0, 0, 1], origin: [0, 0, 0] }
    motor:    { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-0.5, 0.5] }
    link:     { mass: 1.6, com: [0, 0, 0.06], inertia: [0.0035, 0.0035, 0.0020, 0, 0, 0] }
  - name: j2
    joint:    { axis: [0, 1, 0], origin: [0, 0, 0.12] }
    link:     { mass: 1.2, com: [0.15, 0, 0], inertia: [0.0006, 0.0095, 0.0095, 0.01, 0, 0] }
    motor:    { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-0.5, 0.5] }
    friction: { viscous: 2.0e-4 }
  - name: j3
    joint:    { axis: [0, 1, 0], origin: [0.30, 0, 0] }
    link:     { mass: 0.8, com: [0.125, 0, 0], inertia: [0.0003, 0.0045, 0.0045, 0, 0, 0] }
    motor:    { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-0.5, 0.5] }
    friction: { viscous: 2.0e-4 }
