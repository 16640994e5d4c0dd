name: panda
urdf: ../urdf/panda.urdf
tip_link: panda_hand
gravity: [0, 0, -9.81]
rotor_coupling: false
motor: { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-1.0, 1.0] }
friction: { viscous: 2.0e-4 }
