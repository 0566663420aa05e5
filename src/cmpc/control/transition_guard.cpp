#include "cmpc/control/transition_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmpc/math/units.hpp"
#include "cmpc/plan/command_filter.hpp"  // approach

namespace cmpc {

namespace {

// Times that are sums of ticks are compared with this slack (rounding of the sums).
constexpr double kTimeTolerance_s = 1e-9;
constexpr double kMinHeight_m = 1e-3;

/// The speeds a gait may be entered at (rule 2): its entry speeds, capped by its envelope.
struct EntryLimits {
  double vx_forward_mps, vx_backward_mps, vy_mps, yaw_rate_radps;  // all >= 0
};

EntryLimits entry_limits(const TransitionParams& p, const GaitTable& gaits, const Envelope& envelope, GaitId gait) {
  const GaitParams& g = gaits[static_cast<int>(gait)];
  EntryLimits l{g.entry_max_vx_mps, g.entry_max_vx_mps, g.entry_max_vy_mps, g.entry_max_yaw_rate_dps * kDegToRad};
  if (!p.envelope_clamp || !envelope.present() || gait == GaitId::kStand || !envelope.of(gait).listed) return l;
  // a gait is not entered faster than it holds; never below stand's entry speeds (the body still)
  const GaitEnvelope& e = envelope.of(gait);
  const GaitParams& still = gaits[static_cast<int>(GaitId::kStand)];
  auto cap = [](double entry, double held, double floor) { return std::max(floor, std::min(entry, held)); };
  l.vx_forward_mps = cap(l.vx_forward_mps, e.vx_max_mps, still.entry_max_vx_mps);
  l.vx_backward_mps = cap(l.vx_backward_mps, -e.vx_min_mps, still.entry_max_vx_mps);
  l.vy_mps = cap(l.vy_mps, e.vy_max_mps, still.entry_max_vy_mps);
  l.yaw_rate_radps = cap(l.yaw_rate_radps, e.yaw_rate_max_dps * kDegToRad, still.entry_max_yaw_rate_dps * kDegToRad);
  return l;
}

/// The low-passed speeds are within the entry limits.
bool within_entry(const EntryLimits& l, const GuardState& s) {
  return (s.vx_f_mps >= 0.0 ? s.vx_f_mps <= l.vx_forward_mps : -s.vx_f_mps <= l.vx_backward_mps) &&
         std::abs(s.vy_f_mps) <= l.vy_mps && std::abs(s.yaw_rate_f_radps) <= l.yaw_rate_radps;
}

}  // namespace

GuardState settled_guard_state(const TransitionParams& params) {
  GuardState s;
  s.still_s = params.settle_time_s;
  return s;
}

OperatorCommand envelope_command(const TransitionParams& p, const GaitTable& gaits, const Envelope& envelope,
                                 GaitId running, double speed_scale, double ground_tilt_deg, const OperatorCommand& raw,
                                 std::uint32_t& flags) {
  OperatorCommand c = raw;
  auto for_tilt = [&](GaitId g) { return ground_tilt_deg <= gaits[static_cast<int>(g)].max_tilt_deg; };
  if (!for_tilt(c.gait)) {
    flags |= kGuardTilt;
    c.gait = for_tilt(running) ? running : p.stepping_gait;
  }
  if (!p.envelope_clamp || !envelope.present()) return c;
  if (!envelope.of(c.gait).listed) {
    flags |= kGuardRefused;
    c.gait = running;
  }
  OperatorCommand clamped;
  if (c.gait == GaitId::kStand) {  // its velocities step in the stepping gait (rule 1)
    clamped = clamp_to_envelope(envelope.of(p.stepping_gait), speed_scale, c);
    clamped.body_height_m = clamp_to_envelope(envelope.of(GaitId::kStand), 1.0, c).body_height_m;
  } else {
    clamped = clamp_to_envelope(envelope.of(c.gait), speed_scale, c);
  }
  if (clamped.vx_mps != c.vx_mps || clamped.vy_mps != c.vy_mps || clamped.yaw_rate_radps != c.yaw_rate_radps ||
      clamped.body_height_m != c.body_height_m)
    flags |= kGuardEnvelope;
  return clamped;
}

void guard_command(const TransitionParams& p, const GaitTable& gaits, const Envelope& envelope, const GuardInput& in,
                   const OperatorCommand& operator_command, double dt_s, GuardState& s, GuardOutput& out) {
  std::uint32_t envelope_flags = 0;
  const OperatorCommand raw = envelope_command(p, gaits, envelope, in.running, in.speed_scale, in.ground_tilt_deg,
                                               operator_command, envelope_flags);
  const double a = dt_s / (p.speed_filter_time_s + dt_s);
  s.vx_f_mps += a * (in.vx_mps - s.vx_f_mps);
  s.vy_f_mps += a * (in.vy_mps - s.vy_f_mps);
  s.yaw_rate_f_radps += a * (in.yaw_rate_radps - s.yaw_rate_f_radps);
  s.still_s = within_entry(entry_limits(p, gaits, envelope, GaitId::kStand), s) ? s.still_s + dt_s : 0.0;

  const bool moving = std::abs(raw.vx_mps) > p.command_deadband_mps || std::abs(raw.vy_mps) > p.command_deadband_mps ||
                      std::abs(raw.yaw_rate_radps) > p.command_deadband_dps * kDegToRad;
  // stand with a command within the dead band: zero (a stand cannot follow any velocity)
  OperatorCommand cmd = raw;
  if (raw.gait == GaitId::kStand && !moving) cmd.vx_mps = cmd.vy_mps = cmd.yaw_rate_radps = 0.0;
  out.command = cmd;
  out.flags = envelope_flags;
  const bool push = p.push_recovery && in.running == GaitId::kStand && in.capture_margin_m < 0.0;
  if (moving || push) s.still_s = 0.0;
  const bool settled = s.still_s >= p.settle_time_s - kTimeTolerance_s;

  // rules 1 and 3: which gait the command means
  GaitId target = raw.gait;
  if (raw.gait == GaitId::kStand) {
    if (s.stepping && !moving && settled) s.stepping = s.pushed = false;
    if (moving) s.stepping = true;
    if (push) s.stepping = s.pushed = true;
    if (s.stepping) {
      target = p.stepping_gait;
      out.flags |= s.pushed ? kGuardPushRecovery : kGuardStepping;
    }
  } else {
    s.stepping = s.pushed = false;
  }
  out.command.gait = target;
  const bool shaped = cmd.vx_mps != raw.vx_mps || cmd.vy_mps != raw.vy_mps || cmd.yaw_rate_radps != raw.yaw_rate_radps;
  if (target == in.running || (push && target == p.stepping_gait)) {  // running, or a push: at once
    if (shaped) out.flags |= kGuardClamped;
    s.requested = target;
    return;
  }

  // rule 2: the switch waits until the target gait can take over; the command is brought there
  const EntryLimits g = entry_limits(p, gaits, envelope, target);
  const bool can_enter = s.requested == target || (within_entry(g, s) && (target != GaitId::kStand || settled));
  const double m = p.entry_margin, dv = p.decel_mps2 * dt_s, dw = p.yaw_decel_dps2 * kDegToRad * dt_s;
  const double vx_max = m * g.vx_forward_mps, vx_min = -m * g.vx_backward_mps, vy_max = m * g.vy_mps;
  const double w_max = m * g.yaw_rate_radps;
  out.command.vx_mps = approach(in.followed_vx_mps, std::clamp(cmd.vx_mps, vx_min, vx_max), dv);
  out.command.vy_mps = approach(in.followed_vy_mps, std::clamp(cmd.vy_mps, -vy_max, vy_max), dv);
  out.command.yaw_rate_radps = approach(in.followed_yaw_rate_radps, std::clamp(cmd.yaw_rate_radps, -w_max, w_max), dw);
  if (out.command.vx_mps != raw.vx_mps || out.command.vy_mps != raw.vy_mps ||
      out.command.yaw_rate_radps != raw.yaw_rate_radps)
    out.flags |= kGuardClamped;
  if (can_enter) {
    out.flags |= kGuardSwitchPending;
    s.requested = target;
  } else {
    out.flags |= kGuardDeferred;
    out.command.gait = in.running;
    s.requested = in.running;
  }
}

double capture_point_margin_m(const std::array<Vec3, kNumLegs>& feet, const Vec3& p_com_world_m,
                              const Vec3& v_com_world_mps, double height_m, double gravity_mps2, double margin_m) {
  const double omega0 = std::sqrt(gravity_mps2 / std::max(height_m, kMinHeight_m));  // 1/s
  const Eigen::Vector2d cp = p_com_world_m.head<2>() + v_com_world_mps.head<2>() / omega0;
  constexpr std::array<int, kNumLegs> kRing = {kFrontRight, kFrontLeft, kHindLeft, kHindRight};
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kNumLegs; ++i) {
    const Eigen::Vector2d a = feet[kRing[i]].head<2>(), b = feet[kRing[(i + 1) % kNumLegs]].head<2>();
    const Eigen::Vector2d e = b - a, r = cp - a;
    const double length = e.norm();
    if (length <= 0.0) continue;
    d = std::min(d, (e.x() * r.y() - e.y() * r.x()) / length);  // > 0 left of a -> b: inside
  }
  return d - margin_m;
}

}  // namespace cmpc
