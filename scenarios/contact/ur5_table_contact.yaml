# The UR5 on the MuJoCo plant driving its end effector into a table (ur5_table.xml, top at
# z = 0.05 m): the reference lowers the shoulder from -0.8 to -0.5 rad and back, and the last
# link (a sphere of radius 0.04 m) meets the table from about t = 1.4 s; the contact holds the
# arm off the reference while the controller pushes. Links: ur5_arm.xml (mrm-ftc export-mjcf ur5
# --collision); motors and Coulomb friction: the UR5 robot file's. The armature model.
# Run with the paper's controller and the baselines: scripts/mujoco_contact.sh (docs/arms.md).
plant:
  engine: mujoco
  mjcf: ur5_table.xml
  modules:
    - {joint: shoulder_pan_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-2, 2]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
    - {joint: shoulder_lift_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-2, 2]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
    - {joint: elbow_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-2, 2]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
    - {joint: wrist_1_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-0.5, 0.5]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
    - {joint: wrist_2_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-0.5, 0.5]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
    - {joint: wrist_3_joint, motor: {rotor_inertia: 3.4499999999999998e-05, gear_ratio: 101, torque_limits: [-0.5, 0.5]}, friction: {coulomb: 0.0040000000000000001, stribeck: 0, stribeck_decay: 0, smoothing_velocity: 0.001}}
simulation:
  duration: 8.0           # s
  control_period: 1.0e-4  # s
reference:                # rad
  q: ["0", "-0.8 + 0.15*(1 - cos(t))", "1.2", "-0.4", "0", "0"]
controller:
  type: nn_itsmc          # `--controller pid_smc|nftsmc` for the baselines
output:
  every: 10
