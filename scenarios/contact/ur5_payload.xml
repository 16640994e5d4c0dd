<!-- The UR5 (ur5_arm.xml: mrm-ftc export-mjcf ur5 --collision) holding a 2 kg payload: a free
     body welded to the last link (equality "grasp") at the arm's reference configuration q = 0.
     ur5_payload_release.yaml switches the weld off mid-run: the load changes at once. -->
<mujoco model="ur5_payload">
  <include file="ur5_arm.xml"/>
  <worldbody>
    <body name="payload" pos="0.81725 0.10915 -0.07">
      <freejoint name="payload_free"/>
      <inertial pos="0 0 0" mass="2" diaginertia="0.00213 0.00213 0.00213"/>
      <geom name="payload" type="box" size="0.04 0.04 0.04" contype="2" conaffinity="2"/>
    </body>
  </worldbody>
  <equality>
    <weld name="grasp" body1="wrist_3_joint" body2="payload"/>
  </equality>
</mujoco>
