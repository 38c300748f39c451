<!--
  The Apprentice robot: a round mobile base on planar joints (slide x, slide y, hinge yaw), a
  head that pans, and a right arm that can swing round and lift to point.
  Every joint is driven by an actuator; the controllers in sim/controllers.py only set ctrl.
  The velocity actuators' ctrlrange is the hardware speed limit (m/s, rad/s); the controllers
  clip lower still in a crowd. sim/scene.py adds the mall and the people to this file's world.
-->
<mujoco model="apprentice_robot">
  <compiler angle="radian"/>
  <!-- Contacts are off: the robot and people never touch (the social rules keep them apart)
       and walls are only visual, so the physics is joint dynamics and stays far faster than
       real time. -->
  <option timestep="0.01" integrator="implicitfast">
    <flag contact="disable"/>
  </option>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.35 0.35 0.35"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.75 0.8 0.9" rgb2="0.95 0.95 0.97"
             width="32" height="32"/>
    <!-- No specular highlight: a shiny floor washes out the top-down view. -->
    <material name="matte" specular="0" shininess="0" reflectance="0"/>
  </asset>
  <worldbody>
    <body name="robot" pos="0 0 0">
      <joint name="base_x" type="slide" axis="1 0 0" damping="2"/>
      <joint name="base_y" type="slide" axis="0 1 0" damping="2"/>
      <joint name="base_yaw" type="hinge" axis="0 0 1" damping="2"/>
      <geom name="base" type="cylinder" size="0.3 0.2" pos="0 0 0.2" mass="30" rgba="0.92 0.92 0.96 1"/>
      <geom name="bumper" type="box" size="0.06 0.18 0.05" pos="0.28 0 0.3" mass="0.5" rgba="0.1 0.5 0.9 1"/>
      <geom name="torso" type="capsule" size="0.14 0.3" pos="0 0 0.75" mass="8" rgba="0.92 0.92 0.96 1"/>
      <body name="head" pos="0 0 1.25">
        <joint name="head_pan" type="hinge" axis="0 0 1" range="-2.6 2.6" damping="0.2"/>
        <geom name="head" type="sphere" size="0.14" mass="1.5" rgba="0.95 0.95 1 1"/>
        <geom name="eyes" type="box" size="0.02 0.08 0.025" pos="0.13 0 0.02" mass="0.05" rgba="0.1 0.1 0.1 1"/>
        <!-- Looks along the head's +x (forward). -->
        <camera name="head_cam" pos="0.16 0 0.02" xyaxes="0 -1 0 0 0 1" fovy="70"/>
      </body>
      <!-- gravcomp: the shoulder servo holds the arm up without a steady droop. -->
      <body name="arm" pos="0 -0.2 1.0" gravcomp="1">
        <joint name="arm_yaw" type="hinge" axis="0 0 1" range="-2.6 2.6" damping="0.3"/>
        <!-- Positive lift raises the arm from hanging down (0) to pointing forward (pi/2). -->
        <joint name="arm_lift" type="hinge" axis="0 -1 0" range="-0.2 1.8" damping="0.3"/>
        <geom name="arm" type="capsule" fromto="0 0 0 0 0 -0.5" size="0.04" mass="1" rgba="0.2 0.5 0.9 1"/>
        <site name="hand" pos="0 0 -0.52" size="0.05" rgba="0.9 0.3 0.2 1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <velocity name="drive_x" joint="base_x" kv="400" ctrlrange="-1 1"/>
    <velocity name="drive_y" joint="base_y" kv="400" ctrlrange="-1 1"/>
    <velocity name="drive_yaw" joint="base_yaw" kv="150" ctrlrange="-1.5 1.5"/>
    <position name="head_pan" joint="head_pan" kp="5" dampratio="1" ctrlrange="-2.6 2.6"/>
    <position name="arm_yaw" joint="arm_yaw" kp="10" dampratio="1" ctrlrange="-2.6 2.6"/>
    <position name="arm_lift" joint="arm_lift" kp="20" dampratio="1" ctrlrange="-0.2 1.8"/>
  </actuator>
</mujoco>
