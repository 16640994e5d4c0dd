# The UR5 on the MuJoCo plant with a 2 kg payload welded to its last link (ur5_payload.xml),
# released at t = 5 s (the weld "grasp" switched off): the load on joints 2-4 drops at once.
# The links are ur5_arm.xml's (mrm-ftc export-mjcf ur5 --collision); the motors and Coulomb
# friction are the UR5 robot file's (plant: block from mrm-ftc export-mjcf ur5 --collision
# --plant ur5_payload.xml). The armature model: no rotor coupling terms (docs/model.md).
# Run with the paper's controller and the baselines: scripts/mujoco_contact.sh (docs/arms.md).
plant:
  engine: mujoco
  mjcf: ur5_payload.xml
  modules:
    - {joint: shoulder_pan_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-2, 2]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
    - {joint: shoulder_lift_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-2, 2]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
    - {joint: elbow_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-2, 2]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
    - {joint: wrist_1_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-0.5, 0.5]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
    - {joint: wrist_2_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-0.5, 0.5]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
    - {joint: wrist_3_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-0.5, 0.5]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
  release:
    - {equality: grasp, at: 5.0}
simulation:
  duration: 10.0          # s
  control_period: 1.0e-4  # s (10 kHz), zero-order hold
reference:                # rad; starts at q = 0 (stretched out horizontally) at rest, where the payload was welded
  q: ["0.6*sin(0.8*t)",
      "-0.4*sin(0.6*t)",
      "0.5*sin(0.7*t)",
      "0.5*(cos(0.9*t) - 1)",
      "0.6*sin(1.1*t)",
      "0.8*sin(1.3*t)"]
controller:
  type: nn_itsmc          # `--controller pid_smc|nftsmc` for the baselines
output:
  every: 10               # one row per ms
