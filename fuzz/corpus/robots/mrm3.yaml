name: mrm3
gravity: [0.0, 0.0, -9.81]        # m/s^2, base frame
rotor_coupling: true              # paper Eq. (1) with the rotors' coupling to preceding joints
modules:
  - name: j1                      # base yaw
    joint:    { axis: [0, 0, 1], origin: [0, 0, 0] }          # origin: in the previous joint's frame, m
    link:     { mass: 1.6, com: [0, 0, 0.06], inertia: [0.0035, 0.0035, 0.0020, 0, 0, 0] }   # kg, m, kg m^2
    motor:    { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-0.5, 0.5] }     # kg m^2, -, N m (motor side, rated)
    friction: { viscous: 2.0e-4, coulomb: 4.0e-3, stribeck: 2.0e-3, stribeck_decay: 50, smoothing_velocity: 1.0e-3 }
  - name: j2                      # shoulder pitch
    joint:    { axis: [0, 1, 0], origin: [0, 0, 0.12] }
    link:     { mass: 1.2, com: [0.15, 0, 0], inertia: [0.0006, 0.0095, 0.0095, 0, 0, 0] }
    motor:    { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-0.5, 0.5] }
    friction: { viscous: 2.0e-4, coulomb: 4.0e-3, stribeck: 2.0e-3, stribeck_decay: 50, smoothing_velocity: 1.0e-3 }
  - name: j3                      # elbow pitch
    joint:    { axis: [0, 1, 0], origin: [0.30, 0, 0] }
    link:     { mass: 0.8, com: [0.125, 0, 0], inertia: [0.0003, 0.0045, 0.0045, 0, 0, 0] }
    motor:    { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-0.5, 0.5] }
    friction: { viscous: 2.0e-4, coulomb: 4.0e-3, stribeck: 2.0e-3, stribeck_decay: 50, smoothing_velocity: 1.0e-3 }
