#pragma once
// The ground's friction as the controller has felt it (proprioception only). The MPC's friction
// pyramid, eqs. (23)-(24): |f_x|, |f_y| <= mu f_z, is built with the estimate mu_est instead of
// the nominal mpc.mu, so that on a slippery floor the MPC asks the feet for what the ground holds
// and the plan slows down (the tracking cost can no longer be met) rather than the feet slipping.
//
// A stance foot slips when the ground cannot hold the force the leg pushes with. A foot counts as
// slipping when, at least settle_s after its touch-down and settle_s before its scheduled lift-off
// (while it unloads it drags), its horizontal world velocity
//   v_foot = v_trunk + omega x (R p_foot_body) + R J dq
// exceeds slip_speed_mps, and its vertical speed does not (it is on the ground, neither reaching
// down to it nor lifting off), for slip_time_s in a row while the MPC has it carry at least
// min_load_fraction of the robot's weight (f_z >= min_load_fraction m g: a barely loaded foot
// drags at any force ratio); one slip per episode of sliding. The ratio rho = |f_xy| / f_z
// that the ground failed to hold bounds its friction from above. In the direction
// (cos a, sin a) the foot pushed, the pyramid holds up to mu / max(|cos a|, |sin a|) (sqrt(2) mu
// at its corners), so after a slip
//   mu_est <- min(mu_est, margin rho max(|cos a|, |sin a|)) = min(mu_est, margin max(|f_x|, |f_y|) / f_z)
// puts the pyramid's bound in that direction at margin x the ratio that slipped. A slip that
// would put mu_est below min_mu is not taken for the ground's friction (a foot sliding off a step's
// edge, or barely loaded, slides at any force ratio) and is ignored. Without a slip
// mu_est recovers towards the nominal mu (a slippery patch ends):
//   mu_est <- min(mu_nominal, mu_est + recovery_per_s dt).
// On a felt slope (the ground's normal n not vertical, estimate/ground_plane.hpp) f_x, f_y and
// f_z are the force's components along the tangents t1, t2 and n of the MPC's leaning pyramid
// (mpc/condense.hpp, force_constraints), so the estimate is the ground's own friction there too.
// Feet that have just landed (impact, the foot still moving) are not judged. Slips on a ground
// with more friction than mpc.mu cannot raise the estimate above it.
//
// Pure functions of (params, observation, state): allocation free, no exceptions.
#include <array>

#include "cmpc/math/types.hpp"

namespace cmpc {

struct FrictionEstimateParams {
  bool enabled = true;              ///< false: mu_est stays the nominal mu
  double min_mu = 0.3;              ///< the estimate never goes below this; a slip that implies less is ignored
  double slip_speed_mps = 0.3;      ///< horizontal stance-foot speed that counts as sliding
  double slip_time_s = 0.01;        ///< ... for this long, in a row
  double min_load_fraction = 0.1;   ///< judged only while carrying this fraction of the weight
  double settle_s = 0.03;           ///< not within this of touch-down (the foot is still stopping) or of lift-off
  double margin = 0.7;              ///< after a slip the pyramid holds this fraction of the ratio that slipped
  double max_step = 0.15;           ///< one slip lowers the estimate by at most this fraction of it
  double recovery_per_s = 0.05;     ///< mu_est's rise towards the nominal mu without slips (per second)
};

/// One tick's view of one foot.
struct FrictionFoot {
  bool contact = false;             ///< the controller treats the foot as in stance
  double time_in_contact_s = 0.0;   ///< since its touch-down
  double stance_time_left_s = 0.0;  ///< until the gait lifts it off (0: the schedule has it in swing)
  bool sliding = false;             ///< the foot moves along the ground (contact_point_sliding, or the estimator's slip test)
  Vec3 f_cmd_world_N = Vec3::Zero();  ///< the force the MPC asks of it
};

struct FrictionEstimate {
  double mu = 0.6;                                ///< mu_est (start: the nominal mu)
  std::array<double, kNumLegs> sliding_s{};       ///< how long each foot has been sliding (this episode)
  long slips = 0;                                 ///< slips detected since the start
};

/// The contact point moves along the ground faster than slip_speed_mps while its vertical speed is
/// below it (on the ground, neither reaching down to it nor lifting off it).
bool contact_point_sliding(const FrictionEstimateParams& params, const Vec3& v_contact_world_mps);

/// The estimate at the nominal mu (clamped to min_mu from below).
FrictionEstimate initial_friction_estimate(const FrictionEstimateParams& params, double mu_nominal);

/// One tick (see the header comment). Returns true when a slip lowered mu_est this tick.
/// ground_normal_world: the felt ground's unit normal ((0, 0, 1) on level ground).
bool update_friction_estimate(const FrictionEstimateParams& params, double mu_nominal, double weight_N,
                              const std::array<FrictionFoot, kNumLegs>& feet, double dt_s, FrictionEstimate& est,
                              const Vec3& ground_normal_world = Vec3::UnitZ());

}  // namespace cmpc
