#include "cmpc/gait/gait_schedule.hpp"

#include <cmath>

namespace cmpc {

namespace {

double frac(double x) { return x - std::floor(x); }

}  // namespace

double leg_local_phase(const GaitParams& gait, int leg, double phase) { return frac(phase - gait.offsets[leg]); }

bool leg_in_stance(const GaitParams& gait, int leg, double phase) {
  const double s = gait.stance_fractions[leg];
  if (s >= 1.0) return true;
  if (s <= 0.0) return false;
  return leg_local_phase(gait, leg, phase) < s;
}

LegPhase leg_phase(const GaitParams& gait, int leg, double phase) {
  const double s = gait.stance_fractions[leg];
  const double local = leg_local_phase(gait, leg, phase);
  LegPhase out;
  if (s >= 1.0) {
    out.stance = true;
    out.phase = local;
    out.time_left_s = gait.period_s;  // never ends
  } else if (s <= 0.0) {
    out.stance = false;
    out.phase = 0.5;  // held at the apex of a swing that never lands
    out.time_left_s = gait.period_s;
  } else if (local < s) {
    out.stance = true;
    out.phase = local / s;
    out.time_left_s = (s - local) * gait.period_s;
  } else {
    out.stance = false;
    out.phase = (local - s) / (1.0 - s);
    out.time_left_s = (1.0 - local) * gait.period_s;
  }
  return out;
}

void contact_table(const GaitParams& gait, double phase, int horizon, double dt_s, ContactTable& table) {
  for (int n = 0; n < horizon; ++n) {
    const double p = phase + (n + 0.5) * dt_s / gait.period_s;
    for (int leg = 0; leg < kNumLegs; ++leg) table[n][leg] = leg_in_stance(gait, leg, p);
  }
}

GaitScheduler::GaitScheduler(const GaitTable& gaits, GaitId initial)
    : gaits_(gaits), current_(initial), pending_(initial) {}

void GaitScheduler::request(GaitId gait) {
  pending_ = gait;
  if (current_ == GaitId::kStand && pending_ != current_) {  // from four feet: start at once
    current_ = pending_;
    phase_ = 0.0;
  }
}

void GaitScheduler::advance(double dt_s) {
  const double next = phase_ + dt_s / gait().period_s;
  if (next >= 1.0 && pending_ != current_) {
    current_ = pending_;
    phase_ = 0.0;
    return;
  }
  phase_ = frac(next);
}

}  // namespace cmpc
