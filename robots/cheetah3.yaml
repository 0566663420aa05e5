# MIT Cheetah 3: every parameter of the simulated robot, in one place (the single source of truth;
# the MJCF is generated from this file at run time, robots/cheetah3.xml is a checked-in copy kept
# in sync by a test). Numbers: the identified multibody values (sources: docs/robot.md).
#
# Frames: body x forward, y left, z up, origin at the trunk COM. Leg order 0 FR, 1 FL, 2 HR, 3 HL.
# Values with a y component are given for a LEFT leg; right legs mirror y.
# Joint conventions (see src/cmpc/robot/robot_model.hpp): q = 0 is the leg hanging straight down;
# ab/ad rotates about body +x (positive moves the foot to the left), hip and knee rotate about
# body -y (positive swings the foot forward). Nominal stance: hip < 0, knee > 0 (knee behind the
# hip, "knee backward").
name: cheetah3
envelope: envelopes/cheetah3.yaml       # the measured operating envelope (tools/envelope.py)
gravity_mps2: 9.81

trunk:
  mass_kg: 26.6
  size_m: [0.6, 0.256, 0.2]               # box, COM at its centre
  inertia_kgm2: [0.234, 0.887, 0.943]     # diagonal, about the COM

leg:
  abad_axis_m: [0.3, 0.128, 0.0]          # |x|, y (left) of the ab/ad axis from the trunk COM
  abad_link_m: 0.045                      # ab/ad axis -> hip axis, along y (outward)
  thigh_m: 0.342                          # hip axis -> knee axis, along -z at q = 0
  shank_m: 0.345                          # knee axis -> foot centre, along -z at q = 0
  links:                                  # mass; COM in the link frame (left leg); diagonal inertia about the COM
    # ab/ad Ixx: data sheet 0.00013, raised to 0.00014 so that Ixx + Izz > Iyy holds strictly (MuJoCo checks it)
    abad:  {mass_kg: 1.645, com_m: [0.0, 0.064, -0.004], inertia_kgm2: [0.00014, 0.00024, 0.00011]}
    # thigh and shank: the identified COMs are published in the source's own link axes, the ab/ad
    # frame turned by pi about z (x backward, y rightward); here in body-parallel link axes, x and y
    # negated (the thigh's COM sits outboard of the hip). Diagonal inertias are the same in both.
    thigh: {mass_kg: 1.071, com_m: [0.001, 0.030, -0.098], inertia_kgm2: [0.0090, 0.0083, 0.0022]}
    shank: {mass_kg: 0.902, com_m: [-0.025, -0.004, -0.049], inertia_kgm2: [0.0205, 0.0244, 0.0050]}
  rotor:                                  # one per joint: ab/ad rotor on the trunk at the ab/ad axis,
    mass_kg: 0.5267                       # hip and knee rotors on the ab/ad link at the hip axis
    inertia_spin_kgm2: 0.001
    inertia_transverse_kgm2: 0.0005

joints:                                   # [ab/ad, hip, knee]
  gear_ratio: [7.667, 7.667, 8.846]
  armature_kgm2: [0.058, 0.060, 0.068]    # reflected rotor inertia (rotor inertia x gear^2)
  damping_Nms_per_rad: 0.1
  friction_loss_Nm: 1.0
  range_rad:
    abad: [-1.0, 1.0]
    hip: [-3.1, 3.1]
    knee: [0.0, 2.95]

motor:
  torque_constant_Nm_per_A: 0.266
  resistance_ohm: 0.45
  bus_voltage_V: 65.0
  motor_torque_max_Nm: 27.2               # informative; the joint torque limit below governs
  joint_torque_limit_Nm: [250.0, 250.0, 250.0]    # [ab/ad, hip, knee], both directions
  joint_velocity_limit_radps: [21.0, 21.0, 21.0]  # [ab/ad, hip, knee] no-load speeds of the torque-speed line

foot:
  radius_m: 0.02
  friction: 0.9                           # contact friction = min(foot, ground)

nominal_stance:
  body_height_m: 0.45                     # trunk COM above flat ground
  foot_x_m: 0.3                           # |x| of the foot centres from the trunk COM
  foot_y_m: 0.173                         # |y| (= ab/ad y + ab/ad link)

lying:                                    # `initial: lying`: trunk on the ground, legs folded
  trunk_height_m: 0.1005                  # trunk COM height (half the box height + 0.5 mm)
  foot_z_m: -0.078                        # foot centres relative to the trunk COM (x, y nominal)

sensors:                                  # white noise standard deviations and constant biases
  encoder_position_noise_rad: 0.0002
  encoder_velocity_noise_radps: 0.02
  gyro_noise_radps: 0.003
  gyro_bias_radps: [0.002, -0.001, 0.0015]
  accel_noise_mps2: 0.05
  accel_bias_mps2: [0.03, -0.02, 0.04]
  orientation_noise_rad: 0.001            # of the IMU's own orientation estimate

simulation:
  timestep_s: 0.001                       # <= the 1 ms controller tick; the tick must be a multiple
  cone: elliptic                          # elliptic | pyramidal
  solver: Newton
  iterations: 50
  nconmax: 300
  njmax: 1000

vendor:                                   # MIT Cheetah-Software's leg controller (the identified model's code base)
  name: mit_cheetah_software
  leg_of_slot: [0, 1, 2, 3]               # its legs FR, FL, HR, HL: ours
  joint_sign: [1, 1, 1]                   # its joint angles [ab/ad, hip, knee]: ours, same zero (leg straight down)

# This robot's own values of config/controller.yaml's keys (what must differ with a robot's size;
# everything else is shared by every robot). Cheetah 3 plans with the paper's Table I body, not
# its multibody model's (47.4 kg, diag(1.22, 3.34, 3.80) kg m^2 with products, COM 26 mm behind
# and below the trunk's; 933 N per leg at the nominal stance): the mismatch is the paper's.
controller:
  mpc:
    mass_kg: 43.0                          # Table I
    inertia_body_kgm2: [0.41, 2.1, 2.1]    # Table I, diagonal
    com_body_m: [0.0, 0.0, 0.0]            # the paper's: the body origin is the COM
    f_max_N: 666.0                         # Table I
