name: ur5
urdf: ../urdf/ur5_robot.urdf          # relative to this file
base_link: base_link
tip_link: wrist_3_link
gravity: [0, 0, -9.81]
rotor_coupling: true
motor: { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-2.0, 2.0] }   # kg m^2, -, N m
friction: { viscous: 2.0e-4, coulomb: 4.0e-3 }                                    # N m s/rad, N m
joints:
  wrist_1_joint: { motor: { torque_limits: [-0.5, 0.5] } }
  wrist_2_joint: { motor: { torque_limits: [-0.5, 0.5] } }
  wrist_3_joint: { motor: { torque_limits: [-0.5, 0.5] } }
