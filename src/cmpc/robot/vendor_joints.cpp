#include "cmpc/robot/vendor_joints.hpp"

#include <algorithm>
#include <cmath>

namespace cmpc {

namespace {

/// out[3 s + j] = sign[j] in[3 leg_of_slot[s] + j] + offset[j].
Vec12 to_vendor(const VendorJointMap& m, const Vec12& in, const Vec3& offset) {
  Vec12 out;
  for (int s = 0; s < kNumLegs; ++s)
    for (int j = 0; j < kJointsPerLeg; ++j) out[3 * s + j] = m.sign[j] * in[3 * m.leg_of_slot[s] + j] + offset[j];
  return out;
}

/// The inverse: out[3 leg_of_slot[s] + j] = sign[j] (in[3 s + j] - offset[j]) (sign[j] = 1 / sign[j]).
Vec12 from_vendor(const VendorJointMap& m, const Vec12& in, const Vec3& offset) {
  Vec12 out;
  for (int s = 0; s < kNumLegs; ++s)
    for (int j = 0; j < kJointsPerLeg; ++j) out[3 * m.leg_of_slot[s] + j] = m.sign[j] * (in[3 * s + j] - offset[j]);
  return out;
}

}  // namespace

bool is_valid(const VendorJointMap& m) {
  std::array<int, kNumLegs> sorted = m.leg_of_slot;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < kNumLegs; ++i)
    if (sorted[i] != i) return false;
  for (int j = 0; j < kJointsPerLeg; ++j)
    if (std::abs(m.sign[j]) != 1.0 || !std::isfinite(m.offset_rad[j])) return false;
  return true;
}

Vec12 joint_angles_to_vendor(const VendorJointMap& m, const Vec12& q) { return to_vendor(m, q, m.offset_rad); }
Vec12 joint_angles_from_vendor(const VendorJointMap& m, const Vec12& q) { return from_vendor(m, q, m.offset_rad); }
Vec12 joint_rates_to_vendor(const VendorJointMap& m, const Vec12& x) { return to_vendor(m, x, Vec3::Zero()); }
Vec12 joint_rates_from_vendor(const VendorJointMap& m, const Vec12& x) { return from_vendor(m, x, Vec3::Zero()); }

}  // namespace cmpc
