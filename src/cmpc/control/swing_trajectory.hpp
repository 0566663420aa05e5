#pragma once
// The swing foot's path from lift-off to the foothold (Sec. II-D): in x-y a minimum-jerk
// (quintic) blend, in z a rise to the apex and a descent, each a quintic with zero velocity and
// acceleration at its ends. Position, velocity and acceleration come out together (the
// feed-forward of eq. 2 needs a_ref).
//
// SwingShape times the pieces as fractions of the swing: the rise ends (apex) at apex_phase, the
// x-y blend runs from xy_start_phase to xy_end_phase. The paper's symmetric arc is apex 0.5 and
// x-y over [0, 1]. An earlier apex with the x-y motion starting a little later lifts the foot
// clear of whatever it stood against (a stair riser, debris) before it moves forward, and an
// x-y blend that ends before touch-down brings the foot down from above its foothold. The
// narrower x-y window makes the foot faster, which long fast steps (gallop, bound) cannot afford:
// where the plain arc's mean x-y speed |p_end - p_start| / duration would exceed
// max_mean_xy_speed_mps in the shaped window, the shape is blended back toward the plain arc
// (all three fractions by one factor) until it does not, reaching the plain arc at most.
// `weight` scales the shape the same way (the controller gives it from the commanded swing
// height: the shape is for stepping over things, which is what a raised swing asks for).
#include "cmpc/math/types.hpp"

namespace cmpc {

struct SwingPoint {
  Vec3 p_world_m = Vec3::Zero();
  Vec3 v_world_mps = Vec3::Zero();
  Vec3 a_world_mps2 = Vec3::Zero();
};

struct SwingShape {
  double apex_phase = 0.5;      ///< fraction of the swing at which the apex is reached, (0, 1)
  double xy_start_phase = 0.0;  ///< the x-y blend starts here ...
  double xy_end_phase = 1.0;    ///< ... and ends here (0 <= start < end <= 1)
  double max_mean_xy_speed_mps = 1e9;  ///< the shape gives way to the plain arc above this mean x-y speed
  double weight = 1.0;                 ///< how much of the shape applies (0: the plain arc, 1: all of it)
};

/// The quintic s(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1] and its first two derivatives in u.
void min_jerk(double u, double& s, double& ds, double& dds);

/// The swing reference at progress `phase` in [0, 1] of a swing lasting duration_s, from
/// p_start to p_end, with the apex swing_height_m above the higher of the two end points.
SwingPoint swing_reference(const Vec3& p_start_world, const Vec3& p_end_world, double swing_height_m,
                           double phase, double duration_s, const SwingShape& shape = {});

}  // namespace cmpc
