# models/panda.yaml with what MuJoCo represents exactly (viscous friction only, rotor_coupling
# false; the acceptance fixture robots/panda.yaml), for the plant-step comparison with MuJoCo
# (bench/mujoco_compare.cpp, docs/performance.md).
name: panda_viscous
urdf: ../models/urdf/panda.urdf
tip_link: panda_hand
gravity: [0, 0, -9.81]
rotor_coupling: false
motor: { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-1.0, 1.0] }
friction: { viscous: 2.0e-4 }
