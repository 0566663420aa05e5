#pragma once
// The robot's immutable parameters (robots/<name>.yaml, read by src/cmpc/config/robot_file.hpp): geometry, inertials, joints, motors,
// nominal stance, sensors. MPC-independent and simulator-independent (no MuJoCo here).
//
// Frames and conventions (shared with the generated MJCF, src/cmpc/sim/mjcf_builder.hpp):
// - Body frame: x forward, y left, z up, origin at the trunk's base point (paper Fig. 3: the trunk
//   COM; a robot whose trunk COM is elsewhere gives it as trunk_com_body_m, e.g. Go2's 21 mm ahead).
// - Legs: 0 FR, 1 FL, 2 HR, 3 HL; side sign -1 right, +1 left; fore-aft sign +1 front, -1 hind.
// - Each leg is a chain trunk -> ab/ad link -> thigh -> shank, joints [ab/ad, hip, knee]:
//     ab/ad: axis body +x through p_abad_body_m[leg]; positive q moves the foot to the left (+y).
//     hip:   axis -y through the hip point, abad_link_m outward (side sign) from the ab/ad axis.
//     knee:  axis -y through the knee point, thigh_m below the hip point (at q = 0).
//   Positive hip/knee angles swing the foot forward. The foot centre is shank_m below the knee
//   plus foot_offset_m (shank frame, y mirrored for right legs; zero for Cheetah 3).
// - q = 0 (all joints) is the leg hanging straight down, foot centre at
//   p_abad + (0, side * abad_link_m, -(thigh_m + shank_m)) + foot offset.
// - Joint ranges are per leg: ab/ad given for the left legs and mirrored for the right ones
//   ([min, max] -> [-max, -min]); the hind legs' hip range may differ from the front legs'.
// - Torque and speed limits are per joint type [ab/ad, hip, knee], the same on every leg.
// - The nominal stance is the "knee backward" branch: hip < 0, knee > 0 (knee behind the hip).
// - Each link frame has its origin on its joint axis and is parallel to the body frame at q = 0.
#include <array>
#include <map>
#include <string>

#include "cmpc/math/types.hpp"
#include "cmpc/robot/vendor_joints.hpp"

namespace cmpc {

/// Mass, COM and rotational inertia of a rigid body in its own frame.
struct Inertial {
  double mass_kg = 0.0;
  Vec3 com_m = Vec3::Zero();              ///< in the link frame
  Mat3 inertia_kgm2 = Mat3::Zero();       ///< about the COM, link-frame axes
};

/// Inertial with y mirrored (left leg data -> right leg): COM y and the xy/yz products flip.
Inertial mirror_y(const Inertial& in);

/// Combined inertial of two bodies expressed in the same frame (parallel-axis theorem).
Inertial combine(const Inertial& a, const Inertial& b);

/// Joint index inside a leg.
enum LegJoint : int { kAbad = 0, kHip = 1, kKnee = 2 };

/// Sensor noise model of the real robot (white noise standard deviations, constant biases).
struct SensorNoiseParams {
  double encoder_position_noise_rad = 0.0;
  double encoder_velocity_noise_radps = 0.0;
  double gyro_noise_radps = 0.0;
  Vec3 gyro_bias_radps = Vec3::Zero();
  double accel_noise_mps2 = 0.0;
  Vec3 accel_bias_mps2 = Vec3::Zero();
  double orientation_noise_rad = 0.0;
};

/// Simulator settings carried by the robot file (used only by src/cmpc/sim).
struct SimulationParams {
  double timestep_s = 0.001;
  std::string cone = "elliptic";   ///< elliptic | pyramidal
  std::string solver = "Newton";   ///< Newton | CG | PGS
  int iterations = 50;
  int nconmax = 500;
  int njmax = 2000;
};

/// Every parameter of the robot. Immutable after load_robot_model (config/robot_file.hpp) (copy and edit to derive a
/// variant, e.g. robot_overrides).
struct RobotModel {
  std::string name;
  std::string source_path;          ///< the yaml it came from
  /// The file's `envelope:` (control/envelope.hpp), resolved against the robot file's folder;
  /// empty: none.
  std::string envelope_file;
  double gravity_mps2 = 9.81;

  // trunk
  double trunk_mass_kg = 0.0;
  Vec3 trunk_size_m = Vec3::Zero();            ///< full box extents
  Vec3 trunk_inertia_kgm2 = Vec3::Zero();      ///< diagonal about the COM
  Vec3 trunk_com_body_m = Vec3::Zero();        ///< trunk COM from the body origin (the trunk box's centre)

  // leg geometry
  std::array<Vec3, kNumLegs> p_abad_body_m{};  ///< ab/ad axis origin per leg, body frame
  double abad_link_m = 0.0;                    ///< ab/ad axis -> hip axis (along side * y)
  double thigh_m = 0.0;                        ///< hip -> knee
  double shank_m = 0.0;                        ///< knee -> foot centre, along -z at q = 0
  Vec3 foot_offset_m = Vec3::Zero();           ///< foot centre from (0, 0, -shank_m), shank frame, left leg

  // link inertials as given (left leg, without rotors) and the rotor
  std::array<Inertial, kJointsPerLeg> link_left{};   ///< [ab/ad link, thigh, shank]
  double rotor_mass_kg = 0.0;
  double rotor_inertia_spin_kgm2 = 0.0;
  double rotor_inertia_transverse_kgm2 = 0.0;
  /// Moving-link inertials per leg, rotors included (the hip and knee rotors ride on the ab/ad
  /// link at the hip axis), mirrored for right legs: what the leg dynamics uses.
  std::array<std::array<Inertial, kJointsPerLeg>, kNumLegs> link_inertial{};

  // joints [ab/ad, hip, knee]
  Vec3 gear_ratio = Vec3::Ones();
  Vec3 armature_kgm2 = Vec3::Zero();
  double damping_Nms_per_rad = 0.0;
  double friction_loss_Nm = 0.0;
  std::array<Vec3, kNumLegs> q_min_rad{};      ///< per leg [ab/ad, hip, knee] (mirrored, see above)
  std::array<Vec3, kNumLegs> q_max_rad{};

  // motors
  double torque_constant_Nm_per_A = 0.0;
  double resistance_ohm = 0.0;
  double bus_voltage_V = 0.0;
  double motor_torque_max_Nm = 0.0;
  Vec3 joint_torque_limit_Nm = Vec3::Constant(250.0);     ///< [ab/ad, hip, knee], both directions
  Vec3 joint_velocity_limit_radps = Vec3::Constant(21.0);  ///< [ab/ad, hip, knee] no-load speed

  // foot
  double foot_radius_m = 0.02;
  double foot_friction = 0.9;

  // nominal stance and the lying start
  double nominal_body_height_m = 0.45;
  std::array<Vec3, kNumLegs> p_foot_nominal_body_m{};  ///< foot centres, body frame, level trunk
  double lying_trunk_height_m = 0.1;
  std::array<Vec3, kNumLegs> p_foot_lying_body_m{};

  SensorNoiseParams sensors;
  SimulationParams simulation;
  VendorJointMap vendor;  ///< the vendor's joint order and signs (a hardware bridge's, robot/vendor_joints.hpp)
  /// The file's `controller:` section as dotted keys of config/controller.yaml -> YAML text: this
  /// robot's own values of the controller's size-dependent settings (e.g. the MPC's body), applied
  /// before a scenario's controller_overrides (load_controller_config, config/controller_file.hpp).
  std::map<std::string, std::string> controller_settings;

  /// Total mass: trunk + 4 legs (links and three rotors each).
  double total_mass_kg() const;
};

/// Foot centre relative to the knee point, in the shank frame of leg `leg` (y mirrored for right legs).
Vec3 foot_from_knee_m(const RobotModel& robot, int leg);

/// The moving-link inertials of one leg [ab/ad link, thigh, shank], rotors included (the hip and
/// knee rotors ride on the ab/ad link at the hip axis), mirrored for right legs: what
/// RobotModel::link_inertial holds.
std::array<Inertial, kJointsPerLeg> leg_link_inertials(const RobotModel& robot, int leg);

/// The robot with other actuator limits (a scenario's robot_overrides): the joint torque limit
/// and the speed at which the motor's torque falls to zero, the same for every joint. Everything
/// else is kept.
RobotModel with_actuator_limits(const RobotModel& robot, double torque_limit_Nm, double velocity_limit_radps);

}  // namespace cmpc
