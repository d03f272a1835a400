<?xml version="1.0"?>
<!-- Franka Emika Panda for Mimic's simulator and its controller's model (one description for both).
     Written for this project from published parameters:
     - kinematics: the Craig (modified DH) table of Franka's documentation; a joint origin is
       Rx(alpha_{i-1}) Tx(a_{i-1}) Tz(d_i), i.e. xyz = (a, -d sin(alpha), d cos(alpha)), rpy = (alpha, 0, 0);
     - arm inertials: Gaz et al., RA-L 2019, Tables VIII/IX (about the CoM, axes of the link frame);
       link 1's CoM z, which the fixed-base dynamics do not see, is -0.04762 as in franka_ros;
     - hand and fingers: franka_ros inertial.yaml; hand = flange Rz(-pi/4); TCP 0.1034 along z_hand;
       fingers prismatic at z_hand 0.0584, 0..0.04 m each, pads 17.5 x 15.2 x 18.5 mm;
     - limits: Franka's joint limit table (position, velocity, torque).
     Collision shapes are simple on purpose: a <cylinder> is simulated as a capsule of that radius
     whose straight part has the cylinder's length (robot/robot_description.hpp). -->
<robot name="panda">
  <link name="panda_link0">
    <collision>
      <origin xyz="-0.04 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/><child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="3.875e-3 2.081e-3 -0.04762" rpy="0 0 0"/>
      <mass value="4.970684"/>
      <inertia ixx="0.70337" ixy="-1.39e-4" ixz="6.772e-3" iyy="0.70661" iyz="1.9169e-2" izz="9.117e-3"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.16"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/><child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="-3.141e-3 -2.872e-2 3.495e-3" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="7.962e-3" ixy="-3.925e-3" ixz="1.0254e-2" iyy="2.811e-2" iyz="7.04e-4" izz="2.5995e-2"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.09 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/><child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="2.7518e-2 3.9252e-2 -6.6502e-2" rpy="0 0 0"/>
      <mass value="3.228604"/>
      <inertia ixx="3.7242e-2" ixy="-4.761e-3" ixz="-1.1396e-2" iyy="3.6155e-2" iyz="-1.2805e-2" izz="1.083e-2"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/><child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-5.317e-2 1.04419e-1 2.7454e-2" rpy="0 0 0"/>
      <mass value="3.587895"/>
      <inertia ixx="2.5853e-2" ixy="7.796e-3" ixz="-1.332e-3" iyy="1.9552e-2" iyz="8.641e-3" izz="2.8323e-2"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.06"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/><child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="-1.1953e-2 4.1065e-2 -3.8437e-2" rpy="0 0 0"/>
      <mass value="1.225946"/>
      <inertia ixx="3.5549e-2" ixy="-2.117e-3" ixz="-4.037e-3" iyy="2.9474e-2" iyz="2.29e-4" izz="8.627e-3"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.16"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/><child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="6.0149e-2 -1.4117e-2 -1.0517e-2" rpy="0 0 0"/>
      <mass value="1.666555"/>
      <inertia ixx="1.964e-3" ixy="1.09e-4" ixz="-1.158e-3" iyy="4.354e-3" iyz="3.41e-4" izz="5.433e-3"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.04"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/><child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="1.0517e-2 -4.252e-3 6.1597e-2" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="1.2516e-2" ixy="-4.28e-4" ixz="-1.196e-3" iyy="1.0027e-2" iyz="-7.41e-4" izz="4.815e-3"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.03"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/><child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8"/>

  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/><child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_hand">
    <inertial>
      <origin xyz="-0.01 0 0.03" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0017"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.05 0.2 0.055"/></geometry>
    </collision>
  </link>

  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/><child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="100"/>
  </joint>
  <link name="panda_leftfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.375e-6" ixy="0" ixz="0" iyy="2.375e-6" iyz="0" izz="7.5e-7"/>
    </inertial>
    <collision>
      <origin xyz="0 0.0076 0.018" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0152 0.036"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.00758 0.04525" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.0152 0.0185"/></geometry>
    </collision>
  </link>

  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/><child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="100"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>
  <link name="panda_rightfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.375e-6" ixy="0" ixz="0" iyy="2.375e-6" iyz="0" izz="7.5e-7"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.0076 0.018" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0152 0.036"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.00758 0.04525" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.0152 0.0185"/></geometry>
    </collision>
  </link>

  <joint name="panda_tcp_joint" type="fixed">
    <parent link="panda_hand"/><child link="panda_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="panda_tcp"/>
</robot>
