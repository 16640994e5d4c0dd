<!-- The UR5 (ur5_arm.xml: mrm-ftc export-mjcf ur5 --collision, links as capsules) and a table
     whose top (z = 0.05 m) the end effector is driven into by ur5_table_contact.yaml. -->
<mujoco model="ur5_table">
  <include file="ur5_arm.xml"/>
  <worldbody>
    <geom name="table" type="box" pos="0.65 0.1 0" size="0.3 0.3 0.05" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"/>
  </worldbody>
</mujoco>
