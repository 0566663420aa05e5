#pragma once
// The swing foot's path from lift-off to the foothold (Sec. II-D): in x-y a minimum-jerk
// (quintic) blend, in z a rise to the apex at mid-swing and a descent, each half a quintic with
// zero velocity and acceleration at its ends. Position, velocity and acceleration come out
// together (the feed-forward of eq. 2 needs a_ref).
#include "cmpc/math/types.hpp"

namespace cmpc {

struct SwingPoint {
  Vec3 p_world_m = Vec3::Zero();
  Vec3 v_world_mps = Vec3::Zero();
  Vec3 a_world_mps2 = Vec3::Zero();
};

/// The quintic s(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1] and its first two derivatives in u.
void min_jerk(double u, double& s, double& ds, double& dds);

/// The swing reference at progress `phase` in [0, 1] of a swing lasting duration_s, from
/// p_start to p_end, with the apex swing_height_m above the higher of the two end points.
SwingPoint swing_reference(const Vec3& p_start_world, const Vec3& p_end_world, double swing_height_m,
                           double phase, double duration_s);

}  // namespace cmpc
