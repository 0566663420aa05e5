# Unitree Go2: every parameter of the simulated robot, in one place (the MJCF is generated from this
# file at run time; robots/go2.xml is a checked-in copy kept in sync by a test).
#
# Sources (named in words in each comment):
#   [URDF]  Unitree's unitree_ros repository (BSD-3-Clause), go2_description URDF, the current
#           version (rotor links added 2024-09).
#   [menag] Google DeepMind's MuJoCo Menagerie (BSD-3-Clause), unitree_go2 go2.xml, "derived from
#           the publicly available URDF".
#   [umj]   Unitree's unitree_mujoco simulator (BSD-3-Clause), go2 model and SDK bridge.
#   [sdk]   Unitree's unitree_sdk2 (BSD-3-Clause): the Go2 joint index and stand examples.
#   [rl]    Unitree's unitree_rl_lab (Apache-2.0): the "Go2HV" actuator torque-speed curve.
#
# Frames: body x forward, y left, z up, origin at the URDF's base link frame (the trunk's COM is
# 21 mm ahead of it, trunk.com_m); legs 0 FR, 1 FL, 2 HR, 3 HL; values for the LEFT FRONT leg,
# right legs mirror y. Joint conventions are ours (robots/cheetah3.yaml): Unitree's "hip, thigh,
# calf" are our ab/ad, hip, knee; its thigh and calf turn about +y (positive swings the foot
# BACKWARD), so hip and knee angles and ranges here are Unitree's negated ([a, b] -> [-b, -a]).
# Not representable in this schema (approximations): the inertia products are dropped (largest:
# trunk xz 1.48e-3, thigh yz 8.1e-4 kg m^2); the hind legs' ab/ad-link COM x (+5.4 mm in [URDF])
# takes the front legs' value (-5.4 mm); the rotors sit at the joint axes (in [URDF] the ab/ad rotor
# is 8.1 cm inboard of the ab/ad axis, the hip rotor on the ab/ad axis, the knee rotor on the thigh).
name: go2
envelope: envelopes/go2.yaml       # the measured operating envelope (tools/envelope.py)
gravity_mps2: 9.81

trunk:
  mass_kg: 6.921                          # [URDF] base link (its two 1 g head collision links dropped)
  com_m: [0.021112, 0.0, -0.005366]       # [URDF] base link COM
  size_m: [0.3762, 0.0935, 0.114]         # [URDF] collision box
  inertia_kgm2: [0.02448, 0.098077, 0.107]  # [URDF] diagonal about the COM (products dropped)

leg:
  abad_axis_m: [0.1934, 0.0465, 0.0]      # [URDF] hip joint origin in the base frame
  abad_link_m: 0.0955                     # [URDF] thigh joint origin, along y
  thigh_m: 0.213                          # [URDF] calf joint origin, along -z
  shank_m: 0.213                          # [URDF] foot frame, along -z from the calf joint
  foot_offset_m: [-0.002, 0.0, 0.0]       # [URDF] the foot sphere's centre in the foot frame (also [menag])
  links:                                  # [URDF] mass; COM (left front leg); diagonal inertia about the COM
    abad:  {mass_kg: 0.678, com_m: [-0.0054, 0.00194, -0.000105], inertia_kgm2: [0.00048, 0.000884, 0.000596]}
    thigh: {mass_kg: 1.152, com_m: [-0.00374, -0.0223, -0.0327], inertia_kgm2: [0.00584, 0.0058, 0.00103]}
    # calf (0.154 kg) and foot (0.04 kg at the calf end) combined by the parallel-axis theorem
    shank: {mass_kg: 0.194, com_m: [0.00435, -0.000774, -0.135206], inertia_kgm2: [0.0013946, 0.0014155, 0.0000435]}
  rotor:                                  # [URDF] each of the 12 rotor links (Unitree's own Go1 values, copied)
    mass_kg: 0.089
    inertia_spin_kgm2: 0.000111842
    inertia_transverse_kgm2: 0.000059647

joints:                                   # [ab/ad, hip, knee]
  # chosen: Unitree publishes no gear ratio; 6.33 is its GO-M8010-6 retail actuator's (said by third
  # parties to be similar), and the knee's 1.917 extra reduction is the ratio of [URDF]'s knee limits
  gear_ratio: [6.33, 6.33, 12.13]
  armature_kgm2: [0.00448, 0.00448, 0.01646]  # rotor spin inertia x gear^2 from the above ([menag]: 0.01 on every joint)
  damping_Nms_per_rad: 0.1                # [umj] (the URDF has none, [menag] 2)
  friction_loss_Nm: 0.2                   # [menag] and [umj]
  range_rad:                              # [URDF] (also [menag], [umj]), in our signs
    abad: [-1.0472, 1.0472]               # +-60 deg
    hip: [-3.4907, 1.5708]                # front legs: Unitree [-90, 200] deg
    hip_hind: [-4.5379, 0.5236]           # hind legs: Unitree [-30, 260] deg
    knee: [0.83776, 2.7227]               # Unitree [-156, -48] deg

motor:
  # chosen: Unitree publishes no electrical constants. Only their product Kt V / R = 5.8 N m (the
  # motor's stall torque) matters here: with the no-load speeds below it puts the torque-speed line
  # through the corner of [rl]'s Go2HV curve (20.2 N m at 13.5 rad/s, no load at 30 rad/s) at the
  # ab/ad and hip, and through the same curve scaled by the knee's 1.917 at the knee.
  torque_constant_Nm_per_A: 0.0967
  resistance_ohm: 0.4
  bus_voltage_V: 24.0
  motor_torque_max_Nm: 3.744              # informative: 23.7 N m / 6.33
  joint_torque_limit_Nm: [23.7, 23.7, 45.43]      # [URDF] effort limits ([menag], [umj] ctrlrange)
  joint_velocity_limit_radps: [30.1, 30.1, 15.70]  # [URDF] velocity limits, taken as no-load speeds ([rl] Go2HV: 30)

foot:
  radius_m: 0.022                         # [URDF] and [menag] foot sphere
  friction: 0.8                           # [menag] foot friction; contact friction = min(foot, ground)

nominal_stance:
  body_height_m: 0.33                     # base origin height of Unitree's RL default pose ([rl]); [sdk] stand: 0.36
  foot_x_m: 0.1934                        # under the ab/ad axes
  foot_y_m: 0.142                         # ab/ad y + ab/ad link (0.0465 + 0.0955)

lying:                                    # `initial: lying`: trunk resting on the folded legs
  trunk_height_m: 0.128                   # [sdk] crouch pose's base height (knee 2.65 rad; the range stops at 2.72)
  foot_z_m: -0.1035                       # foot bottoms 2.5 mm above the ground

sensors:                                  # chosen (as Cheetah 3): nothing public for the Go2
  encoder_position_noise_rad: 0.0002
  encoder_velocity_noise_radps: 0.02
  gyro_noise_radps: 0.003
  gyro_bias_radps: [0.002, -0.001, 0.0015]
  accel_noise_mps2: 0.05
  accel_bias_mps2: [0.03, -0.02, 0.04]
  orientation_noise_rad: 0.001

simulation:
  timestep_s: 0.001                       # chosen: the 1 ms controller tick ([menag] uses 2 ms)
  cone: elliptic                          # [menag]
  solver: Newton
  iterations: 50
  nconmax: 300
  njmax: 1000

vendor:                                   # [sdk] JointIndex: 0 FR_hip, 1 FR_thigh, 2 FR_calf, 3 FL_hip, .. 11 RL_calf
  name: unitree_sdk2
  leg_of_slot: [0, 1, 2, 3]               # SDK legs FR, FL, RR, RL: our 0 FR, 1 FL, 2 HR, 3 HL
  joint_sign: [1, -1, -1]                 # [URDF] hip about +x as our ab/ad; thigh and calf about +y (ours: -y)
  joint_offset_rad: [0.0, 0.0, 0.0]       # [URDF] zero with the leg straight down, as ours

# This robot's own values of config/controller.yaml's keys: what must differ with a robot's size
# (everything else, and config/gaits.yaml Froude-scaled to this height, is shared by every robot).
# The MPC's body is this file's multibody model at the nominal stance (no mpc.mass_kg here).
# The start-up joint stiffness scales with the weight's torque at the hip: Cheetah 3's x (m h) /
# (47.4 kg x 0.45 m). The contact thresholds stay the shared ones: weight-scaled (20 N) they passed
# 9 of this robot's 15 scenarios, the shared 60 N 10 (Mini Cheetah's are weight-scaled: 12 of 15
# against 10).
# The step limit is the same fraction of the leg's horizontal reach at the nominal height as
# Cheetah 3's (docs/robot.md): 0.30 m x 0.206 / 0.519 m. The reach is sqrt(l^2 - h^2), l the hip-to-foot
# distance at the knee's least bend (0.838 rad: 0.389 m); the shared 0.30 m is out of this leg's reach.
controller:
  contact:
    observer_gravity_filter_s: 0.005      # Cheetah 3: 0 (nominal g). In flight the nominal-g observer reads this leg's weight, 22.5 N; with the accelerometer's specific force about 0 (in-place pronk 19 of 20 noise seeds against 5)
  standup:
    kp_Nm_per_rad: 100.0                   # Cheetah 3: 400 N m/rad
    kd_Nms_per_rad: 3.0                   # Cheetah 3: 12 N m s/rad
  footholds:
    max_step_from_hip_m: 0.12             # Cheetah 3: 0.30 m (a 1.4 m/s sideways kick rolled it 16-18 deg with 0.30, 14.7 with 0.12)
