<mujoco model="mini_cheetah">
<!-- generated from mini_cheetah.yaml by cmpc::sim::build_mjcf; do not edit -->
<compiler autolimits="true" angle="radian"/>
<option timestep="0.001" gravity="0 0 -9.81" cone="elliptic" solver="Newton" iterations="50" integrator="Euler"/>
<size nconmax="300" njmax="1000"/>
<visual><global offwidth="1280" offheight="720"/><quality offsamples="0"/></visual>
<default>
<geom contype="0" conaffinity="0" condim="3"/>
<default class="visual"><geom group="1" rgba="0.7 0.2 0.2 1"/></default>
<default class="robot_collision"><geom contype="1" conaffinity="0" group="2" rgba="0.1 0.1 0.1 1"/></default>
<default class="terrain"><geom contype="1" conaffinity="1" group="0" friction="0.8 0.005 0.0001" rgba="0.36 0.38 0.41 1" material="terrain"/></default>
</default>
<asset>
<texture name="grid" type="2d" builtin="checker" rgb1="0.35 0.4 0.45" rgb2="0.45 0.5 0.55" width="512" height="512"/>
<material name="grid" texture="grid" texrepeat="1 1" texuniform="true"/>
<material name="terrain" specular="0.05" shininess="0.1"/>
</asset>
<worldbody>
<light name="sun" pos="0 0 5" dir="0 0 -1" directional="true"/>
<body name="trunk" pos="0 0 0.45" quat="1 0 0 0">
<freejoint name="root"/>
<inertial pos="0 0 0" mass="3.3" fullinertia="0.011253 0.036203 0.042673 0 0 0"/>
<geom name="trunk" class="robot_collision" type="box" size="0.19 0.049 0.05" rgba="0.3 0.3 0.35 1"/>
<site name="imu" pos="0 0 0" size="0.01"/>
<camera name="track" mode="trackcom" pos="0 -2.5 0.6" xyaxes="1 0 0 0 0.25 1"/>
<body name="FR_abad_rotor" pos="0.19 -0.049 0"><inertial pos="0 0 0" mass="0.055" fullinertia="6.3e-05 3.3e-05 3.3e-05 0 0 0"/></body>
<body name="FR_abad" pos="0.19 -0.049 0">
<joint name="FR_abad" type="hinge" axis="1 0 0" range="-1 1" armature="0.00227" damping="0.01" frictionloss="0.2"/><inertial pos="0 -0.036 0" mass="0.54" fullinertia="0.000381 0.00056 0.000444 0 0 0"/>
<geom class="visual" type="cylinder" size="0.05 0.03" pos="0 -0.062 0" zaxis="0 1 0"/>
<body name="FR_hip_rotor" pos="0 -0.062 0"><inertial pos="0 0 0" mass="0.055" fullinertia="3.3e-05 6.3e-05 3.3e-05 0 0 0"/></body>
<body name="FR_knee_rotor" pos="0 -0.062 0"><inertial pos="0 0 0" mass="0.055" fullinertia="3.3e-05 6.3e-05 3.3e-05 0 0 0"/></body>
<body name="FR_thigh" pos="0 -0.062 0">
<joint name="FR_hip" type="hinge" axis="0 -1 0" range="-3.1 3.1" armature="0.00227" damping="0.01" frictionloss="0.2"/><inertial pos="0 0.016 -0.02" mass="0.634" fullinertia="0.001983 0.002103 0.000408 0 0 0"/>
<geom class="visual" type="capsule" size="0.025" fromto="0 0 0 0 0 -0.209"/>
<body name="FR_shank" pos="0 0 -0.209">
<joint name="FR_knee" type="hinge" axis="0 -1 0" range="0 2.95" armature="0.00548" damping="0.01" frictionloss="0.2"/><inertial pos="0 0 -0.061" mass="0.064" fullinertia="0.000245 0.000248 6e-06 0 0 0"/>
<geom class="visual" type="capsule" size="0.018" fromto="0 0 0 0 0 -0.195"/>
<geom name="FR_foot" class="robot_collision" contype="3" type="sphere" size="0.015" pos="0 -0.004 -0.195" friction="0.8 0.005 0.0001"/>
<site name="FR_foot" pos="0 -0.004 -0.195" size="0.005"/>
</body>
</body>
</body>
<body name="FL_abad_rotor" pos="0.19 0.049 0"><inertial pos="0 0 0" mass="0.055" fullinertia="6.3e-05 3.3e-05 3.3e-05 0 0 0"/></body>
<body name="FL_abad" pos="0.19 0.049 0">
<joint name="FL_abad" type="hinge" axis="1 0 0" range="-1 1" armature="0.00227" damping="0.01" frictionloss="0.2"/><inertial pos="0 0.036 0" mass="0.54" fullinertia="0.000381 0.00056 0.000444 0 0 0"/>
<geom class="visual" type="cylinder" size="0.05 0.03" pos="0 0.062 0" zaxis="0 1 0"/>
<body name="FL_hip_rotor" pos="0 0.062 0"><inertial pos="0 0 0" mass="0.055" fullinertia="3.3e-05 6.3e-05 3.3e-05 0 0 0"/></body>
<body name="FL_knee_rotor" pos="0 0.062 0"><inertial pos="0 0 0" mass="0.055" fullinertia="3.3e-05 6.3e-05 3.3e-05 0 0 0"/></body>
<body name="FL_thigh" pos="0 0.062 0">
<joint name="FL_hip" type="hinge" axis="0 -1 0" range="-3.1 3.1" armature="0.00227" damping="0.01" frictionloss="0.2"/><inertial pos="0 -0.016 -0.02" mass="0.634" fullinertia="0.001983 0.002103 0.000408 0 0 0"/>
<geom class="visual" type="capsule" size="0.025" fromto="0 0 0 0 0 -0.209"/>
<body name="FL_shank" pos="0 0 -0.209">
<joint name="FL_knee" type="hinge" axis="0 -1 0" range="0 2.95" armature="0.00548" damping="0.01" frictionloss="0.2"/><inertial pos="0 0 -0.061" mass="0.064" fullinertia="0.000245 0.000248 6e-06 0 0 0"/>
<geom class="visual" type="capsule" size="0.018" fromto="0 0 0 0 0 -0.195"/>
<geom name="FL_foot" class="robot_collision" contype="3" type="sphere" size="0.015" pos="0 0.004 -0.195" friction="0.8 0.005 0.0001"/>
<site name="FL_foot" pos="0 0.004 -0.195" size="0.005"/>
</body>
</body>
</body>
<body name="HR_abad_rotor" pos="-0.19 -0.049 0"><inertial pos="0 0 0" mass="0.055" fullinertia="6.3e-05 3.3e-05 3.3e-05 0 0 0"/></body>
<body name="HR_abad" pos="-0.19 -0.049 0">
<joint name="HR_abad" type="hinge" axis="1 0 0" range="-1 1" armature="0.00227" damping="0.01" frictionloss="0.2"/><inertial pos="0 -0.036 0" mass="0.54" fullinertia="0.000381 0.00056 0.000444 0 0 0"/>
<geom class="visual" type="cylinder" size="0.05 0.03" pos="0 -0.062 0" zaxis="0 1 0"/>
<body name="HR_hip_rotor" pos="0 -0.062 0"><inertial pos="0 0 0" mass="0.055" fullinertia="3.3e-05 6.3e-05 3.3e-05 0 0 0"/></body>
<body name="HR_knee_rotor" pos="0 -0.062 0"><inertial pos="0 0 0" mass="0.055" fullinertia="3.3e-05 6.3e-05 3.3e-05 0 0 0"/></body>
<body name="HR_thigh" pos="0 -0.062 0">
<joint name="HR_hip" type="hinge" axis="0 -1 0" range="-3.1 3.1" armature="0.00227" damping="0.01" frictionloss="0.2"/><inertial pos="0 0.016 -0.02" mass="0.634" fullinertia="0.001983 0.002103 0.000408 0 0 0"/>
<geom class="visual" type="capsule" size="0.025" fromto="0 0 0 0 0 -0.209"/>
<body name="HR_shank" pos="0 0 -0.209">
<joint name="HR_knee" type="hinge" axis="0 -1 0" range="0 2.95" armature="0.00548" damping="0.01" frictionloss="0.2"/><inertial pos="0 0 -0.061" mass="0.064" fullinertia="0.000245 0.000248 6e-06 0 0 0"/>
<geom class="visual" type="capsule" size="0.018" fromto="0 0 0 0 0 -0.195"/>
<geom name="HR_foot" class="robot_collision" contype="3" type="sphere" size="0.015" pos="0 -0.004 -0.195" friction="0.8 0.005 0.0001"/>
<site name="HR_foot" pos="0 -0.004 -0.195" size="0.005"/>
</body>
</body>
</body>
<body name="HL_abad_rotor" pos="-0.19 0.049 0"><inertial pos="0 0 0" mass="0.055" fullinertia="6.3e-05 3.3e-05 3.3e-05 0 0 0"/></body>
<body name="HL_abad" pos="-0.19 0.049 0">
<joint name="HL_abad" type="hinge" axis="1 0 0" range="-1 1" armature="0.00227" damping="0.01" frictionloss="0.2"/><inertial pos="0 0.036 0" mass="0.54" fullinertia="0.000381 0.00056 0.000444 0 0 0"/>
<geom class="visual" type="cylinder" size="0.05 0.03" pos="0 0.062 0" zaxis="0 1 0"/>
<body name="HL_hip_rotor" pos="0 0.062 0"><inertial pos="0 0 0" mass="0.055" fullinertia="3.3e-05 6.3e-05 3.3e-05 0 0 0"/></body>
<body name="HL_knee_rotor" pos="0 0.062 0"><inertial pos="0 0 0" mass="0.055" fullinertia="3.3e-05 6.3e-05 3.3e-05 0 0 0"/></body>
<body name="HL_thigh" pos="0 0.062 0">
<joint name="HL_hip" type="hinge" axis="0 -1 0" range="-3.1 3.1" armature="0.00227" damping="0.01" frictionloss="0.2"/><inertial pos="0 -0.016 -0.02" mass="0.634" fullinertia="0.001983 0.002103 0.000408 0 0 0"/>
<geom class="visual" type="capsule" size="0.025" fromto="0 0 0 0 0 -0.209"/>
<body name="HL_shank" pos="0 0 -0.209">
<joint name="HL_knee" type="hinge" axis="0 -1 0" range="0 2.95" armature="0.00548" damping="0.01" frictionloss="0.2"/><inertial pos="0 0 -0.061" mass="0.064" fullinertia="0.000245 0.000248 6e-06 0 0 0"/>
<geom class="visual" type="capsule" size="0.018" fromto="0 0 0 0 0 -0.195"/>
<geom name="HL_foot" class="robot_collision" contype="3" type="sphere" size="0.015" pos="0 0.004 -0.195" friction="0.8 0.005 0.0001"/>
<site name="HL_foot" pos="0 0.004 -0.195" size="0.005"/>
</body>
</body>
</body>
</body>
<geom name="floor" class="terrain" type="plane" size="0 0 1" material="grid"/>
</worldbody>
<actuator>
<motor name="FR_abad" joint="FR_abad" gear="1" ctrlrange="-18 18"/>
<motor name="FR_hip" joint="FR_hip" gear="1" ctrlrange="-18 18"/>
<motor name="FR_knee" joint="FR_knee" gear="1" ctrlrange="-27.99 27.99"/>
<motor name="FL_abad" joint="FL_abad" gear="1" ctrlrange="-18 18"/>
<motor name="FL_hip" joint="FL_hip" gear="1" ctrlrange="-18 18"/>
<motor name="FL_knee" joint="FL_knee" gear="1" ctrlrange="-27.99 27.99"/>
<motor name="HR_abad" joint="HR_abad" gear="1" ctrlrange="-18 18"/>
<motor name="HR_hip" joint="HR_hip" gear="1" ctrlrange="-18 18"/>
<motor name="HR_knee" joint="HR_knee" gear="1" ctrlrange="-27.99 27.99"/>
<motor name="HL_abad" joint="HL_abad" gear="1" ctrlrange="-18 18"/>
<motor name="HL_hip" joint="HL_hip" gear="1" ctrlrange="-18 18"/>
<motor name="HL_knee" joint="HL_knee" gear="1" ctrlrange="-27.99 27.99"/>
</actuator>
<sensor>
<framequat name="imu_quat" objtype="site" objname="imu"/>
<gyro name="imu_gyro" site="imu"/>
<accelerometer name="imu_accel" site="imu"/>
</sensor>
</mujoco>
