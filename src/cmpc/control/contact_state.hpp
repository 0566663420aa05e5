#pragma once
// The contact state machine of one leg (Sec. II-C, II-D): the gait schedules lift-off and
// touch-down, contact detection moves them. A swing foot that touches down early (after
// min_swing_phase of its swing) switches to stance at once; a foot not down at its scheduled
// touch-down keeps reaching down (late_reach_m grows) until contact is detected, it is within
// reach of the believed ground, or it has reached max_late_reach_m. A foot in stance whose
// ground force has gone missing (the leg pushes on nothing: it was declared down in the air, or
// slid off an edge) is not on the ground: it goes back to swing, or to reaching down if the
// schedule says stance.
namespace cmpc {

struct ContactStateParams {
  double min_swing_phase = 0.5;         ///< no early touch-down before this fraction of the swing
  double late_reach_speed_mps = 0.6;    ///< how fast a late foot reaches down
  double max_late_reach_m = 0.15;       ///< a late foot is declared down after this much reach
};

struct LegContactState {
  bool contact = true;              ///< the foot is treated as on the ground (stance control)
  bool touchdown_detected = false;  ///< contact came from detection rather than the schedule
  double late_reach_m = 0.0;
};

/// What one tick observed.
struct ContactObservation {
  bool scheduled_stance = true;  ///< the gait schedules stance now
  double phase = 0.0;            ///< progress through the current swing or stance, [0, 1)
  bool leg_can_land = true;      ///< false for a leg the gait holds up (stance fraction 0)
  bool force_contact = false;    ///< the momentum observer's ground force is above threshold
  bool near_ground = false;      ///< the foot is within the touch-down band of the believed ground
  bool ground_force_missing = false;  ///< in stance: the ground has not pushed back for a while
};

enum class ContactEvent { kNone, kLiftOff, kEarlyTouchdown, kLateTouchdown, kLostContact };

/// One tick of the state machine; returns what changed.
ContactEvent update_contact_state(const ContactStateParams& params, const ContactObservation& obs, double dt_s,
                                  LegContactState& state);

}  // namespace cmpc
