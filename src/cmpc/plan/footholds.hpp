#pragma once
// Foothold selection (Sec. V, eq. 33), in the world's x-y plane:
//   p_des = p_ref + v_CoM dt_stance / 2                                          (33)
// p_ref is the point on the ground beneath the hip at touch-down, predicted along the reference
// (commanded velocity and yaw rate). We add two terms, each switchable by its gain:
//   + k_v (v_CoM - v_cmd)            velocity-error feedback (Raibert): steps further out when
//                                    the body is faster than commanded, which brakes it;
//   + 0.5 (h / g) (v_CoM x omega_cmd) the centripetal term for turning while moving.
// The z of the foothold is the ground height the controller believes in (blind: from the feet).
#include "cmpc/math/types.hpp"

namespace cmpc {

struct FootholdParams {
  double velocity_feedback_gain_s = 0.1;  ///< k_v; 0 disables the feedback term
  double centripetal_gain = 1.0;          ///< scales the turning term; 0 disables it
  double max_step_from_hip_m = 0.30;      ///< clamp of |p_des - p_hip| in x-y
  double max_rise_above_feet_m = 0.0;     ///< the controller caps foothold z at the highest stance foot + this
};

struct FootholdInput {
  Vec3 p_hip_world_at_touchdown_m;  ///< hip, predicted along the reference to the touch-down time
  Vec3 v_com_world_mps;             ///< current COM velocity (projected to x-y inside)
  Vec3 v_cmd_world_mps;             ///< commanded COM velocity, world frame
  double yaw_rate_cmd_radps = 0.0;
  double stance_duration_s = 0.0;   ///< Delta t of eq. (33)
  double body_height_m = 0.45;
  double gravity_mps2 = 9.8;
  double ground_z_m = 0.0;
};

/// Eq. (33) plus the documented terms; returns the foothold in world coordinates.
Vec3 foothold(const FootholdParams& params, const FootholdInput& in);

}  // namespace cmpc
