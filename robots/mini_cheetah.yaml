# MIT Mini Cheetah: every parameter of the simulated robot, in one place (the MJCF is generated from
# this file at run time; robots/mini_cheetah.xml is a checked-in copy kept in sync by a test).
#
# Sources (named in words in each comment):
#   [MC.h]  MIT Biomimetic Robotics Lab, Cheetah-Software (MIT License), the multibody model
#           common/include/Dynamics/MiniCheetah.h (inertias "from CAD"), frames in
#           common/src/Dynamics/Quadruped.cpp, actuator model ActuatorModel.h, snapshot 2019-11-21.
#   [rt]    the same repository's hardware limits, robot/src/rt/rt_spi.cpp.
#   [sim]   the same repository's simulator settings, config/simulator-defaults.yaml and
#           sim/src/Simulation.cpp.
#   [paper] Katz, Di Carlo, Kim, "Mini Cheetah: A Platform for Pushing the Limits of Dynamic
#           Quadruped Control", ICRA 2019 (9 kg, 17 N m peak torque, 40 rad/s).
#
# Frames and joint conventions: those of robots/cheetah3.yaml (the same code base): body x forward,
# y left, z up, origin at the trunk COM; legs 0 FR, 1 FL, 2 HR, 3 HL; values for a LEFT leg, right
# legs mirror y; q = 0 leg straight down; ab/ad about +x, hip and knee about -y (positive swings
# the foot forward); stance hip < 0, knee > 0.
# Trap converted here: [MC.h] writes the thigh and shank COMs in a frame turned by pi about z
# (x backward, y rightward); the values below are in body-parallel link axes (x and y negated).
# Not representable in this schema (approximations, all small): the inertia products (largest:
# thigh xy 2.45e-4, ab/ad xy 5.8e-5 kg m^2) are dropped; the rotors sit at the joint axes (in
# [MC.h] the ab/ad rotor is 6.5 cm inboard of the ab/ad axis, the hip rotor 2.2 cm inboard of the
# hip axis, and the knee rotor rides on the thigh, not the ab/ad link).
name: mini_cheetah
envelope: envelopes/mini_cheetah.yaml       # the measured operating envelope (tools/envelope.py)
gravity_mps2: 9.81

trunk:
  mass_kg: 3.3                            # [MC.h] body mass, without the four ab/ad rotors
  size_m: [0.38, 0.098, 0.10]             # [MC.h] body box (contact and drawing only)
  inertia_kgm2: [0.011253, 0.036203, 0.042673]  # [MC.h] CAD inertia about the COM (not the box formula)

leg:
  abad_axis_m: [0.19, 0.049, 0.0]         # [MC.h] ab/ad axis: half body length, half body width
  abad_link_m: 0.062                      # [MC.h] ab/ad axis -> hip axis, along y
  thigh_m: 0.209                          # [MC.h] hip link length
  shank_m: 0.195                          # [MC.h] active knee link length (0.175, 0.20 commented out there)
  foot_offset_m: [0.0, 0.004, 0.0]        # [MC.h] the foot point is 4 mm outboard of the knee (_kneeLinkY_offset)
  links:                                  # [MC.h] mass; COM (left leg, body-parallel axes); diagonal inertia about the COM
    abad:  {mass_kg: 0.54, com_m: [0.0, 0.036, 0.0], inertia_kgm2: [0.000381, 0.000560, 0.000444]}
    thigh: {mass_kg: 0.634, com_m: [0.0, -0.016, -0.02], inertia_kgm2: [0.001983, 0.002103, 0.000408]}
    # shank: [MC.h] lists (6, 248, 245)e-6 before a 90 deg turn about y; in link axes (245, 248, 6)e-6
    shank: {mass_kg: 0.064, com_m: [0.0, 0.0, -0.061], inertia_kgm2: [0.000245, 0.000248, 0.000006]}
  rotor:                                  # [MC.h] each of the 12 rotors
    mass_kg: 0.055
    inertia_spin_kgm2: 0.000063
    inertia_transverse_kgm2: 0.000033

joints:                                   # [ab/ad, hip, knee]
  gear_ratio: [6.0, 6.0, 9.33]            # [MC.h] 6:1 planetary; the knee has one more 1.555:1 stage
  armature_kgm2: [0.00227, 0.00227, 0.00548]  # rotor spin inertia x gear^2, from [MC.h]'s numbers
  damping_Nms_per_rad: 0.01               # [MC.h] joint damping
  friction_loss_Nm: 0.2                   # [MC.h] joint dry friction
  range_rad:                              # chosen here: [MC.h] sets no joint limits; Cheetah 3's ranges
    abad: [-1.0, 1.0]                     # (a hip range wide enough for any gait, the knee backward)
    hip: [-3.1, 3.1]
    knee: [0.0, 2.95]

motor:
  torque_constant_Nm_per_A: 0.075         # [MC.h] motor torque = 1.5 x KT (0.05) x current
  resistance_ohm: 0.173                   # [MC.h]
  bus_voltage_V: 24.0                     # [MC.h] battery
  motor_torque_max_Nm: 3.0                # [MC.h] motor torque cap (informative; the joint limits govern)
  joint_torque_limit_Nm: [18.0, 18.0, 27.99]  # [MC.h] simulation cap 3 N m x gear ([rt] hardware: 17, 17, 26, unconfirmed there)
  joint_velocity_limit_radps: [40.0, 40.0, 25.72]  # [MC.h] no-load speed 24 V / (2 KT gear); [paper] 40 rad/s

foot:
  radius_m: 0.015                         # chosen: [MC.h] uses contact points; a third-party URDF (pybullet_data) uses a 15 mm toe sphere
  friction: 0.9                           # chosen (as Cheetah 3); contact friction = min(foot, ground)

nominal_stance:
  body_height_m: 0.29                     # Cheetah-Software's convex-MPC body height command (ConvexMPCLocomotion.cpp)
  foot_x_m: 0.19                          # under the ab/ad axes
  foot_y_m: 0.115                         # ab/ad y + ab/ad link + foot offset (0.049 + 0.062 + 0.004)

lying:                                    # `initial: lying`: trunk resting on the folded legs
  trunk_height_m: 0.07                    # chosen: the knee range's fold keeps the trunk 2 cm off the ground
  foot_z_m: -0.0525                       # foot bottoms 2.5 mm above the ground (knee 2.89 rad, within range)

sensors:                                  # white noise standard deviations and constant biases
  encoder_position_noise_rad: 0.0002      # chosen (as Cheetah 3)
  encoder_velocity_noise_radps: 0.02      # chosen (as Cheetah 3)
  gyro_noise_radps: 0.005                 # [sim] IMU gyro noise
  gyro_bias_radps: [0.002, -0.001, 0.0015]  # chosen (as Cheetah 3)
  accel_noise_mps2: 0.005                 # [sim] IMU accelerometer noise
  accel_bias_mps2: [0.03, -0.02, 0.04]    # chosen (as Cheetah 3)
  orientation_noise_rad: 0.003            # [sim] IMU quaternion noise

simulation:
  timestep_s: 0.001                       # [sim] 1 ms dynamics step; the tick must be a multiple
  cone: elliptic
  solver: Newton
  iterations: 50
  nconmax: 300
  njmax: 1000

vendor:                                   # [MC.h] frames: the joint vector of Cheetah-Software's leg controller
  name: mit_cheetah_software
  leg_of_slot: [0, 1, 2, 3]               # its legs FR, FL, HR, HL (withLegSigns): ours
  joint_sign: [1, 1, 1]                   # its joint angles [ab/ad, hip, knee]: ours, same zero (leg straight down)
  # (the motor encoders behind it have their own signs, offsets and the knee's 1.555 stage, [rt]:
  # a matter for the motor driver, not for this joint vector)

# This robot's own values of config/controller.yaml's keys: what must differ with a robot's size
# (everything else, and config/gaits.yaml Froude-scaled to this height, is shared by every robot).
# The MPC's body is this file's multibody model at the nominal stance (no mpc.mass_kg here).
# The contact thresholds scale with the weight, Cheetah 3's value x m / 47.4 kg (12 of this robot's
# 15 scenarios pass, against 10 with the shared 60 N); the start-up joint stiffness with the
# weight's torque at the hip, Cheetah 3's x (m h) / (47.4 kg x 0.45 m); the step limit is the same
# fraction of the leg's horizontal reach at the nominal height as Cheetah 3's (docs/robot.md):
# 0.30 m x 0.281 / 0.519 m, the reach sqrt(l^2 - h^2) with l = 0.404 m (knee straight), h = 0.29 m.
controller:
  contact:
    force_threshold_N: 11.0               # Cheetah 3: 60 N (13% of its weight): a trot's foot carries about half the weight
    lost_contact_min_force_N: 19.0        # Cheetah 3: 100 N
  standup:
    kp_Nm_per_rad: 60.0                   # Cheetah 3: 400 N m/rad
    kd_Nms_per_rad: 2.0                   # Cheetah 3: 12 N m s/rad
  mpc:
    weights:
      theta: [2.0, 2.0, 1.0]              # Cheetah 3: [1, 1, 1]: with 1 a 1.4 m/s sideways kick rolls this light body 19.5 deg (12.6 with 2)
  footholds:
    max_step_from_hip_m: 0.16             # Cheetah 3: 0.30 m (out of this leg's reach)
