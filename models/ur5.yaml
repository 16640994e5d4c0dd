# Universal Robots UR5 as six joint modules: kinematics and link inertia from its published URDF
# (urdf/ur5_robot.urdf, unchanged), motors and friction added here: every joint gets `motor` and
# `friction`, `joints` overrides by URDF joint name. Motor quantities are motor side. The motors
# are the benchmark arm's (mrm3): rotor 3.45e-5 kg m^2, gear 101, so +-2 N m motor side is
# +-202 N m at the joint (the UR5's rated 150 N m shoulder and 28 N m wrist torques are in the
# URDF's <limit effort>, unused here; see docs/arms.md). Same as the acceptance fixture tests/fixtures/robots/ur5.yaml.
name: ur5
urdf: urdf/ur5_robot.urdf          # relative to this file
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
