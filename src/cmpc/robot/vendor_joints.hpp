#pragma once
// A robot vendor's joint vector and ours, for a hardware bridge: the vendor's order of legs (each
// leg's joints stay [ab/ad, hip, knee]) and its sign and zero per joint type. With the vendor's
// slot s holding our leg leg_of_slot[s] and joint j of that leg at vendor index 3 s + j:
//   q_vendor[3 s + j]   = sign[j] * q[3 leg_of_slot[s] + j] + offset_rad[j]
//   dq_vendor[3 s + j]  = sign[j] * dq[3 leg_of_slot[s] + j]      (speeds and torques: no offset)
// and the inverses. sign[j] is +1 or -1, leg_of_slot a permutation of 0..3 (RobotModel::vendor,
// read from the robot file's `vendor:` section; the identity map when the file has none).
// Pure functions, no allocation.
#include <array>
#include <string>

#include "cmpc/math/types.hpp"

namespace cmpc {

struct VendorJointMap {
  std::string name = "cmpc";                           ///< whose convention (e.g. the SDK)
  std::array<int, kNumLegs> leg_of_slot = {0, 1, 2, 3};  ///< our leg in each vendor slot
  Vec3 sign = Vec3::Ones();                            ///< [ab/ad, hip, knee], each +1 or -1
  Vec3 offset_rad = Vec3::Zero();                      ///< vendor angle at our q = 0
};

/// Whether leg_of_slot is a permutation of 0..3 and every sign is +1 or -1 (offsets finite).
bool is_valid(const VendorJointMap& map);

/// Our joint angles -> the vendor's (joint_index order in, vendor order out).
Vec12 joint_angles_to_vendor(const VendorJointMap& map, const Vec12& q_rad);
/// The vendor's joint angles -> ours.
Vec12 joint_angles_from_vendor(const VendorJointMap& map, const Vec12& q_vendor_rad);
/// Joint speeds or torques (signs and order only) -> the vendor's.
Vec12 joint_rates_to_vendor(const VendorJointMap& map, const Vec12& x);
/// The vendor's joint speeds or torques -> ours.
Vec12 joint_rates_from_vendor(const VendorJointMap& map, const Vec12& x_vendor);

}  // namespace cmpc
