#include "cmpc/control/contact_state.hpp"

namespace cmpc {

ContactEvent update_contact_state(const ContactStateParams& p, const ContactObservation& obs, double dt,
                                  LegContactState& s) {
  if (s.contact && obs.ground_force_missing) {
    s.contact = false;
    s.touchdown_detected = false;
    s.late_reach_m = 0.0;
    return ContactEvent::kLostContact;
  }
  if (!obs.scheduled_stance) {
    // An early touch-down of this swing keeps the foot down; otherwise the schedule lifts it.
    const bool early_down_this_swing = s.touchdown_detected && obs.phase >= p.min_swing_phase;
    if (s.contact && !early_down_this_swing) {
      s.contact = false;
      s.touchdown_detected = false;
      s.late_reach_m = 0.0;
      return ContactEvent::kLiftOff;
    }
    if (!s.contact && obs.leg_can_land && obs.phase > p.min_swing_phase && obs.force_contact) {
      s.contact = true;
      s.touchdown_detected = true;
      return ContactEvent::kEarlyTouchdown;
    }
    return ContactEvent::kNone;
  }
  if (s.contact) return ContactEvent::kNone;
  s.late_reach_m += p.late_reach_speed_mps * dt;
  if (obs.force_contact || obs.near_ground || s.late_reach_m > p.max_late_reach_m) {
    s.contact = true;
    s.touchdown_detected = obs.force_contact;
    return ContactEvent::kLateTouchdown;
  }
  return ContactEvent::kNone;
}

}  // namespace cmpc
