#pragma once
// Reference trajectory over the MPC horizon from the operator's command (Sec. IV-B): x-y
// velocity (heading frame), yaw rate and body height are commanded; yaw and x-y position are
// integrated from the current state; roll, the roll and pitch rates and z velocity are zero; pitch is
// zero on flat ground and follows the slope the feet have felt otherwise (BodyMotionCommand).
#include <array>

#include "cmpc/common/robot_io.hpp"
#include "cmpc/mpc/mpc_params.hpp"
#include "cmpc/mpc/srbd_model.hpp"

namespace cmpc {

/// The commanded body motion, already in world-frame terms the planner integrates.
struct BodyMotionCommand {
  Vec3 v_heading_mps = Vec3::Zero();  ///< [vx, vy, 0] in the heading (yaw-only) frame
  double yaw_rate_radps = 0.0;
  double z_world_m = 0.45;            ///< COM height target in world z (ground height + body height)
  double pitch_rad = 0.0;             ///< pitch reference: 0 on flat ground (the paper), the ground's
                                      ///< slope when the controller follows the terrain it feels
};

/// x_ref[i] for i = 0..horizon-1: the state after step i of length dt_s, starting from the
/// current body state. The heading-frame velocity turns with the reference yaw, so a commanded
/// forward speed with a yaw rate traces an arc. The gravity state is -gravity_mps2.
void reference_trajectory(const BodyState& now, const BodyMotionCommand& cmd, int horizon, double dt_s,
                          double gravity_mps2, std::array<StateVec, kMaxHorizon>& x_ref);

/// World-frame velocity of the reference at yaw `yaw_rad`.
Vec3 heading_to_world(const Vec3& v_heading, double yaw_rad);
/// Its inverse: a world-frame vector in the heading (yaw-only) frame at yaw `yaw_rad`.
Vec3 world_to_heading(const Vec3& v_world, double yaw_rad);

}  // namespace cmpc
