# models/ur5.yaml with what MuJoCo represents exactly (viscous friction only, rotor_coupling
# false), for the plant-step comparison with MuJoCo (bench/mujoco_compare.cpp, docs/performance.md).
name: ur5_viscous
urdf: ../models/urdf/ur5_robot.urdf
base_link: base_link
tip_link: wrist_3_link
gravity: [0, 0, -9.81]
rotor_coupling: false
motor: { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-2.0, 2.0] }
friction: { viscous: 2.0e-4 }
joints:
  wrist_1_joint: { motor: { torque_limits: [-0.5, 0.5] } }
  wrist_2_joint: { motor: { torque_limits: [-0.5, 0.5] } }
  wrist_3_joint: { motor: { torque_limits: [-0.5, 0.5] } }
