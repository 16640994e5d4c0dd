<mujoco model="ur5">
  <!-- Exported by mrm-ftc from the robot model "ur5" (docs/mujoco_reference.md).
       armature = rotor_inertia * gear_ratio^2 (kg m^2, joint side); damping = gear_ratio * viscous
       (N m s/rad, joint side); motor gear = gear_ratio, so ctrl is the MOTOR-side torque (N m).
       Frames: each body frame is the joint frame, parallel to the base at q = 0; inertial pos is
       the link COM; quat + diaginertia (principal axes, in the joint frame) the inertia about it.
       The rated torque limits are not exported (ctrllimited="false"): the plant saturates at
       its true limits, which a scenario may change. -->
  <!-- Collision geometry: one capsule of radius 0.040000000000000001 m along each link (contype 1, conaffinity 0:
       it touches what has conaffinity 1, never the arm itself), massless. -->
  <!-- NOT REPRESENTED: the model has Coulomb/Stribeck friction (smooth tanh law of the plant).
       MuJoCo cannot represent it (its frictionloss is a constraint, not this law), so it is
       left out; only the viscous part is exported, as joint damping. -->
  <!-- NOT REPRESENTED: rotor_coupling is true. MuJoCo cannot represent the rotor's coupling
       to the preceding joints' motion (paper Eq. 1); only the reflected rotor inertia is
       exported, as armature (exact for rotor_coupling: false). -->
  <compiler angle="radian" inertiafromgeom="false" balanceinertia="false" boundmass="0" boundinertia="0" settotalmass="-1"/>
  <option timestep="0.0001" gravity="0 0 -9.8100000000000005" integrator="RK4">
    <flag contact="enable" constraint="enable" limit="disable" frictionloss="disable" equality="enable"
          passive="enable" gravity="enable" actuation="enable" clampctrl="disable"/>
  </option>
  <default>
    <joint type="hinge" limited="false" frictionloss="0" stiffness="0" springref="0" ref="0" armature="0" damping="0"/>
    <motor ctrllimited="false" forcelimited="false"/>
  </default>
  <worldbody>
    <body name="shoulder_pan_joint" pos="0 0 0.089159000000000002">
      <inertial pos="0 0 0" mass="3.7000000000000002" diaginertia="0.010267495893 0.010267495893 0.0066600000000000001"/>
      <joint name="shoulder_pan_joint" type="hinge" pos="0 0 0" axis="0 0 1" armature="0.35193449999999998" damping="0.020200000000000003" limited="false" frictionloss="0"/>
      <geom name="shoulder_pan_joint_capsule" type="capsule" fromto="0 0 0 0 0.13585 0" size="0.040000000000000001" mass="0" contype="1" conaffinity="0"/>
      <body name="shoulder_lift_joint" pos="0 0.13585 0">
        <inertial pos="0.28000000000000003 0 1.3710560464730293e-12" mass="8.3930000000000007" quat="1.7312231972561973e-12 -1.7312231972561973e-12 0.70710678118654757 0.70710678118654746" diaginertia="0.015107400000000002 0.22689067591000001 0.22689067591000001"/>
        <!-- fullinertia="0.0151074 0.22689067591000001 0.22689067591000001 0 -1.0370261742676579e-12 0" -->
        <joint name="shoulder_lift_joint" type="hinge" pos="0 0 0" axis="0 1 0" armature="0.35193449999999998" damping="0.020200000000000003" limited="false" frictionloss="0"/>
        <geom name="shoulder_lift_joint_capsule" type="capsule" fromto="0 0 0 0.42499999999999999 -0.1197 2.0810714262964325e-12" size="0.040000000000000001" mass="0" contype="1" conaffinity="0"/>
        <body name="elbow_joint" pos="0.42499999999999999 -0.1197 2.0810714262964325e-12">
          <inertial pos="0.25000000000000006 0 1.2241596625273132e-12" mass="2.2749999999999999" quat="1.7312231972561971e-12 -1.7312231972561973e-12 0.70710678118654757 0.70710678118654735" diaginertia="0.0040949999999999997 0.049443313555999999 0.049443313555999999"/>
          <!-- fullinertia="0.0040949999999999997 0.049443313555999999 0.049443313555999999 0 -2.2205430487558295e-13 0" -->
          <joint name="elbow_joint" type="hinge" pos="0 0 0" axis="0 1 0" armature="0.35193449999999998" damping="0.020200000000000003" limited="false" frictionloss="0"/>
          <geom name="elbow_joint_capsule" type="capsule" fromto="0 0 0 0.39225000000000004 0 1.9206997103893286e-12" size="0.040000000000000001" mass="0" contype="1" conaffinity="0"/>
          <body name="wrist_1_joint" pos="0.39225000000000004 0 1.9206997103893286e-12">
            <inertial pos="0 0 0" mass="1.2190000000000001" quat="0 -4.8966386501092529e-12 -0 1" diaginertia="0.11117275553100001 0.11117275553100001 0.21942"/>
            <!-- fullinertia="0.11117275553100001 0.11117275553100001 0.21942 0 -1.0600952820694607e-12 0" -->
            <joint name="wrist_1_joint" type="hinge" pos="0 0 0" axis="0 1 0" armature="0.35193449999999998" damping="0.020200000000000003" limited="false" frictionloss="0"/>
            <geom name="wrist_1_joint_capsule" type="capsule" fromto="0 0 0 0 0.092999999999999999 0" size="0.040000000000000001" mass="0" contype="1" conaffinity="0"/>
            <body name="wrist_2_joint" pos="0 0.092999999999999999 0">
              <inertial pos="0 0 0" mass="1.2190000000000001" quat="0 -4.8966386501092529e-12 -0 1" diaginertia="0.11117275553100001 0.11117275553100001 0.21942"/>
              <!-- fullinertia="0.11117275553100001 0.11117275553100001 0.21942 0 -1.0600952820694607e-12 0" -->
              <joint name="wrist_2_joint" type="hinge" pos="0 0 0" axis="9.7932773002185058e-12 0 -1" armature="0.35193449999999998" damping="0.020200000000000003" limited="false" frictionloss="0"/>
              <geom name="wrist_2_joint_capsule" type="capsule" fromto="0 0 0 9.269252032595432e-13 0 -0.094649999999999998" size="0.040000000000000001" mass="0" contype="1" conaffinity="0"/>
              <body name="wrist_3_joint" pos="9.269252032595432e-13 0 -0.094649999999999998">
                <inertial pos="0 1.3877787807814457e-17 0" mass="0.18790000000000001" quat="0 -4.8966386501092537e-12 -0 1" diaginertia="0.017136473145400004 0.017136473145400004 0.033821999999999998"/>
                <!-- fullinertia="0.0171364731454 0.0171364731454 0.033821999999999998 0 -1.6340599138734045e-13 -6.7762635780344027e-21" -->
                <joint name="wrist_3_joint" type="hinge" pos="0 0 0" axis="0 1 0" armature="0.35193449999999998" damping="0.020200000000000003" limited="false" frictionloss="0"/>
                <geom name="wrist_3_joint_capsule" type="sphere" size="0.040000000000000001" mass="0" contype="1" conaffinity="0"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="shoulder_pan_joint" joint="shoulder_pan_joint" gear="101" ctrllimited="false" forcelimited="false"/>
    <motor name="shoulder_lift_joint" joint="shoulder_lift_joint" gear="101" ctrllimited="false" forcelimited="false"/>
    <motor name="elbow_joint" joint="elbow_joint" gear="101" ctrllimited="false" forcelimited="false"/>
    <motor name="wrist_1_joint" joint="wrist_1_joint" gear="101" ctrllimited="false" forcelimited="false"/>
    <motor name="wrist_2_joint" joint="wrist_2_joint" gear="101" ctrllimited="false" forcelimited="false"/>
    <motor name="wrist_3_joint" joint="wrist_3_joint" gear="101" ctrllimited="false" forcelimited="false"/>
  </actuator>
</mujoco>
