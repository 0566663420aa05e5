#pragma once
// The transition guard: the controller shapes an operator command the running gait cannot take
// safely instead of obeying it blindly (issue 19). Once per tick, before the command filter
// (plan/command_filter.hpp), guard_command maps (rules, guard state, measured motion, raw command)
// to the shaped command the controller follows and a set of flags saying what it did. Three rules:
//
// 1. Velocity in `stand` steps. A `stand` command with a velocity above the dead band
//    (|v_x| or |v_y| > command_deadband_mps, |yaw rate| > command_deadband_dps) runs the stepping
//    gait (transitions.stepping_gait, trot) with that velocity; stand returns once the command is
//    zero and the body is still (rule 2's entry into stand). A command within the dead band is
//    zeroed in stand (a stand cannot follow any velocity: it drifts and falls).
// 2. A switch into a gait G waits until G can take over. G's entry speeds (config/gaits.yaml,
//    entry_max_vx_mps, entry_max_vy_mps, entry_max_yaw_rate_dps) bound the measured speeds at
//    entry, low-passed with speed_filter_time_s:  v_f <- v_f + dt / (tau + dt) (v - v_f).
//    With an envelope (rule 0) each entry speed is capped by G's envelope limit on that axis (a
//    gait is not entered faster than it holds; v_x forward and backward apart), never below
//    stand's entry speeds.
//    While |v_f| exceeds G's entry speeds on any axis (for `stand`: or has not been within them
//    for settle_time_s), the running gait keeps running and each velocity command (forward,
//    sideways, yaw) is ramped from the one being followed (the command filter's) towards the
//    raw command clamped to entry_margin times G's entry speed:
//      v_cmd <- approach(v_followed, clamp(v_raw, -m v_entry, m v_entry), decel dt)
//    (approach as in command_filter.hpp; decel_mps2, yaw_decel_dps2). Once within, G is
//    requested (the gait scheduler switches at the running gait's next cycle boundary) and the
//    clamp holds until G runs, so the speed cannot run off before the switch.
// 3. A push steps. In `stand` the capture point x_cp = x + v / sqrt(g / h) (h: the COM's height
//    above the felt ground) is tested against the polygon of the four feet shrunk by
//    capture_margin_m (capture_point_margin_m below); when it leaves it the stepping gait starts
//    at once (no entry rule: standing still is the danger) with a zero velocity command, its
//    footholds (eq. 33's velocity feedback) catch the body, and stand returns as in rule 2.
//
// 0. Before the rules, the command is kept inside the robot's operating envelope (envelope.hpp,
//    robots/envelopes/<robot>.yaml) when transitions.envelope_clamp is on and the robot has one:
//    a gait the envelope does not list is refused (the running gait goes on, kGuardRefused); the
//    body height is clamped to the commanded gait's range and the velocities scaled onto its
//    ellipsoid (kGuardEnvelope when that changed the command). A `stand` command's velocities
//    (rule 1 steps with them) are bounded by the stepping gait's envelope, its height by stand's.
//    With transitions.envelope_follows_friction the speed limits shrink with the felt friction:
//    s = min(1, mu_felt / envelope_full_speed_mu) (estimate/friction_estimate.hpp), so a robot that
//    slips on a slippery floor slows down (full speed from 0.58, a little below mpc.mu's 0.6: a
//    gallop at 3 m/s on a grippy floor feels slips down to about 0.53 now and then; the value is a
//    measured trade-off, docs/configuration.md).
//    First of all, a gait commanded on ground steeper than its max_tilt_deg (config/gaits.yaml; the
//    stance plane's tilt while it is tilted, estimate/ground_plane.hpp) is not run: the running
//    gait goes on if it may be used there, else the stepping gait (kGuardTilt). Measured on the
//    random operator's ramps (5-15 deg): pronk and three_leg fall there most (docs/reliability.md).
//
// The rules are data: per gait the entry speeds (config/gaits.yaml), the envelope, the rest the
// `transitions:` section of config/controller.yaml (TransitionParams). The same for `cmpc run`,
// `cmpc view` and the gamepad: they all send raw commands to the controller.
// Pure functions over (params, state): allocation free, no exceptions.
#include <array>
#include <cstdint>

#include "cmpc/common/operator_command.hpp"
#include "cmpc/control/envelope.hpp"
#include "cmpc/gait/gait_schedule.hpp"
#include "cmpc/math/types.hpp"

namespace cmpc {

/// The `transitions:` section of config/controller.yaml.
struct TransitionParams {
  GaitId stepping_gait = GaitId::kTrot;  ///< a standing robot steps in this gait (rules 1 and 3)
  double command_deadband_mps = 0.05;    ///< |v_x|, |v_y| commands at most this are zero
  double command_deadband_dps = 3.0;     ///< |yaw rate| commands at most this are zero
  double decel_mps2 = 1.5;               ///< a deferred switch ramps v_x, v_y at this rate
  double yaw_decel_dps2 = 180.0;         ///< ... and the yaw rate at this one
  double entry_margin = 0.8;             ///< ... towards this fraction of the entry speeds
  double speed_filter_time_s = 0.1;      ///< low-pass of the measured speeds the entry rules compare
  double settle_time_s = 0.5;            ///< stand is entered after this long within its entry speeds
  bool push_recovery = true;             ///< rule 3 on or off
  double capture_margin_m = 0.05;        ///< the support polygon is shrunk by this for rule 3
  bool envelope_clamp = true;            ///< rule 0: commands stay inside the robot's envelope
  bool envelope_follows_friction = true; ///< ... whose speed limits shrink with the felt friction ...
  double envelope_full_speed_mu = 0.58;  ///< ... below this felt mu: s = min(1, mu_felt / this)
};

/// What the guard did this tick (bits of GuardOutput::flags, the log's `guard_flags`).
enum GuardFlag : std::uint32_t {
  kGuardStepping = 1u << 0,      ///< `stand` commanded with a velocity: the stepping gait runs (rule 1)
  kGuardPushRecovery = 1u << 1,  ///< the capture point left the support polygon: stepping (rule 3)
  kGuardDeferred = 1u << 2,      ///< a switch waits for the speed: the command is ramped down (rule 2)
  kGuardSwitchPending = 1u << 3, ///< the switch is requested, the command held in the entry speeds
  kGuardClamped = 1u << 4,       ///< rules 1, 2: the velocity command differs from the raw one (inside the envelope)
  kGuardRefused = 1u << 5,       ///< the commanded gait is not in the envelope: the running one goes on (rule 0)
  kGuardEnvelope = 1u << 6,      ///< the command was outside the envelope and was clamped to it (rule 0)
  kGuardTilt = 1u << 7,          ///< the commanded gait is not for ground this steep: another runs (rule 0)
};

/// The measured motion the guard compares (the controller's estimate).
struct GuardInput {
  GaitId running = GaitId::kStand;  ///< the gait the scheduler runs now
  double vx_mps = 0.0;              ///< body velocity, heading frame
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
  /// capture_point_margin_m (below) while `running` is stand; anything >= 0 otherwise.
  double capture_margin_m = 0.0;
  double followed_vx_mps = 0.0;     ///< the velocity command being followed (the command filter's)
  double followed_vy_mps = 0.0;
  double followed_yaw_rate_radps = 0.0;
  /// Rule 0's speed scale s in (0, 1]: min(1, mu_felt / envelope_full_speed_mu), or 1 (envelope_follows_friction off).
  double speed_scale = 1.0;
  /// The felt ground's tilt, deg: the stance plane's when it is tilted, else 0 (estimate/ground_plane.hpp).
  double ground_tilt_deg = 0.0;
};

/// The guard's state over time.
struct GuardState {
  double vx_f_mps = 0.0;  ///< low-passed measured speeds (rule 2)
  double vy_f_mps = 0.0;
  double yaw_rate_f_radps = 0.0;
  double still_s = 0.0;      ///< time the low-passed speeds have been within stand's entry speeds
  bool stepping = false;     ///< stand commanded, the stepping gait runs (rules 1, 3) until settled
  bool pushed = false;       ///< the stepping was started by a push (rule 3)
  GaitId requested = GaitId::kStand;  ///< the gait last requested from the scheduler
};

struct GuardOutput {
  OperatorCommand command;  ///< the shaped command: request command.gait, follow its velocities
  std::uint32_t flags = 0;  ///< GuardFlag bits
};

/// A state for a robot standing still in `stand` (the start of locomotion): settled.
GuardState settled_guard_state(const TransitionParams& params);

/// One tick of dt_s (header comment): updates `state`, writes `out`.
void guard_command(const TransitionParams& params, const GaitTable& gaits, const Envelope& envelope,
                   const GuardInput& in, const OperatorCommand& raw, double dt_s, GuardState& state, GuardOutput& out);

/// Rule 0 alone: `raw` with a gait for ground of ground_tilt_deg (kGuardTilt), inside the
/// envelope (unchanged when the envelope is absent or the clamp off), with kGuardRefused /
/// kGuardEnvelope added to `flags`.
OperatorCommand envelope_command(const TransitionParams& params, const GaitTable& gaits, const Envelope& envelope,
                                 GaitId running, double speed_scale, double ground_tilt_deg, const OperatorCommand& raw,
                                 std::uint32_t& flags);

/// Rule 3's test: the signed distance (m, > 0 inside) of the capture point
/// x_cp = p_xy + v_xy / sqrt(g / h) to the polygon of the four feet (x-y, in the leg order FR, FL,
/// HR, HL: the polygon FR -> FL -> HL -> HR, counter-clockwise seen from above for a robot whose
/// feet are in their usual places), minus margin_m: the smallest distance to the lines through
/// the polygon's edges, negative outside. h <= 0 is taken as 1 mm.
double capture_point_margin_m(const std::array<Vec3, kNumLegs>& feet_world_m, const Vec3& p_com_world_m,
                              const Vec3& v_com_world_mps, double height_m, double gravity_mps2, double margin_m);

}  // namespace cmpc
