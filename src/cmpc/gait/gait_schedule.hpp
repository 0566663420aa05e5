#pragma once
// Gait scheduling (Sec. V): gaits are data (config/gaits.yaml, read by
// src/cmpc/config/controller_file.hpp); the scheduler turns a gait and
// a clock into each leg's phase and the contact table over the MPC horizon.
//
// A leg is in stance while its local phase (phase - offset mod 1) is below its stance fraction.
// Gait changes are requested at any time and take effect at the next safe phase: the start of a
// cycle of the new gait (phase 0), which for every gait here is a touch-down of leg 0 or a
// four-feet instant, so no leg is left mid-swing without a stance to land in.
#include <array>

#include "cmpc/common/contact_table.hpp"
#include "cmpc/common/gait_id.hpp"
#include "cmpc/math/types.hpp"

namespace cmpc {

struct GaitParams {
  GaitId id = GaitId::kStand;
  double period_s = 0.33;
  int horizon_steps = 10;  ///< MPC steps over one cycle
  std::array<double, kNumLegs> offsets{};
  std::array<double, kNumLegs> stance_fractions{1.0, 1.0, 1.0, 1.0};
  /// The measured speeds this gait may be entered at (control/transition_guard.hpp, rule 2):
  /// |v_x|, |v_y| (heading frame) and |yaw rate| at most these; the defaults are stand's.
  double entry_max_vx_mps = 0.15;
  double entry_max_vy_mps = 0.15;
  double entry_max_yaw_rate_dps = 20.0;
  /// The steepest felt ground (the stance plane's tilt, estimate/ground_plane.hpp) the gait is
  /// commanded on, deg: on steeper ground the transition guard runs another gait (rule 0).
  double max_tilt_deg = 90.0;
  /// The velocity command's rate limit while this gait runs (the command filter's
  /// locomotion.max_accel_mps2 when that is lower).
  double max_accel_mps2 = 3.0;
  double mpc_dt_s() const { return period_s / horizon_steps; }
  double stance_duration_s(int leg) const { return stance_fractions[leg] * period_s; }
  double swing_duration_s(int leg) const { return (1.0 - stance_fractions[leg]) * period_s; }
};

/// All gaits, indexed by GaitId.
using GaitTable = std::array<GaitParams, kNumGaits>;

/// Per-leg timing at one instant.
struct LegPhase {
  bool stance = true;        ///< scheduled stance now
  double phase = 0.0;        ///< progress through the current stance or swing, [0, 1)
  double time_left_s = 0.0;  ///< until this stance or swing ends
};

/// Local phase of `leg` in [0, 1) at gait phase `phase` (touch-down at 0).
double leg_local_phase(const GaitParams& gait, int leg, double phase);

/// Is `leg` scheduled in stance at gait phase `phase`?
bool leg_in_stance(const GaitParams& gait, int leg, double phase);

/// The state of one leg at gait phase `phase`.
LegPhase leg_phase(const GaitParams& gait, int leg, double phase);

/// Contact table over the horizon: step n is sampled at the middle of [t + n dt, t + (n+1) dt].
void contact_table(const GaitParams& gait, double phase, int horizon, double dt_s, ContactTable& table);

/// The gait clock with gait changes at safe phases. State over time, so a class.
class GaitScheduler {
 public:
  explicit GaitScheduler(const GaitTable& gaits, GaitId initial = GaitId::kStand);
  /// Request a gait; it starts at the next cycle boundary of the current gait (stand: at once).
  void request(GaitId gait);
  /// Advance the clock by dt_s.
  void advance(double dt_s);
  const GaitParams& gait() const { return gaits_[static_cast<int>(current_)]; }
  GaitId current() const { return current_; }
  GaitId pending() const { return pending_; }
  double phase() const { return phase_; }
  LegPhase leg(int leg) const { return leg_phase(gait(), leg, phase_); }

 private:
  GaitTable gaits_;
  GaitId current_;
  GaitId pending_;
  double phase_ = 0.0;
};

}  // namespace cmpc
