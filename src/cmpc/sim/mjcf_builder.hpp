#pragma once
// Generates the MuJoCo model (MJCF text) of the robot from its RobotModel, so robots/<name>.yaml
// stays the single source of truth. The terrain adds its own XML (src/cmpc/sim/terrain.hpp).
//
// Model layout: a free-floating trunk body "trunk" (box geom centred on the body origin, collides
// with the terrain; inertial at trunk.com_m), site "imu" at the body origin; per leg L in
// {FR, FL, HR, HL}: bodies L_abad, L_thigh, L_shank with hinge joints L_abad (axis +x), L_hip (-y),
// L_knee (-y) (conventions and per-leg ranges: src/cmpc/robot/robot_model.hpp), rotor bodies
// L_abad_rotor (on the trunk) and L_hip_rotor, L_knee_rotor (on L_abad), a sphere geom and site
// L_foot at the shank's end plus the foot offset; one torque motor per joint (gear 1, ctrlrange
// +-the joint type's limit), in joint_index order. Contact bits (no self-collision): trunk contype
// 1 / conaffinity 0, feet contype 3 / conaffinity 0; terrain geoms 1 / 1, heightfields 2 / 2 (feet
// and loose debris touch them, the trunk does not), loose debris 3 / 3.
#include <string>

#include "cmpc/math/types.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc::sim {

inline constexpr const char* kLegPrefix[kNumLegs] = {"FR", "FL", "HR", "HL"};
inline constexpr const char* kJointSuffix[kJointsPerLeg] = {"abad", "hip", "knee"};

struct MjcfOptions {
  bool fixed_base = false;                 ///< weld the trunk to the world (leg-model tests)
  Vec3 trunk_pos_m = Vec3(0.0, 0.0, 0.45); ///< initial (or fixed) trunk position
  Quat trunk_quat = Quat::Identity();      ///< initial (or fixed) trunk orientation
  double payload_kg = 0.0;                 ///< unmodeled mass welded to the trunk (0: none)
  Vec3 payload_offset_body_m = Vec3::Zero();
  double ground_friction = 0.8;            ///< contact friction is min(foot, ground)
  Vec3 torque_limit_Nm = Vec3::Constant(250.0);  ///< motor ctrlrange per joint [ab/ad, hip, knee]
  std::string asset_xml;                   ///< extra <asset> children (terrain heightfields)
  std::string world_xml;                   ///< <worldbody> children; empty: a flat floor plane
};

/// The complete MJCF document.
std::string build_mjcf(const RobotModel& robot, const MjcfOptions& options);

/// Formats a number for MJCF with full round-trip precision ("%.10g").
std::string mjcf_number(double x);
/// Formats a vector as "x y z".
std::string mjcf_vec(const Vec3& v);

}  // namespace cmpc::sim
