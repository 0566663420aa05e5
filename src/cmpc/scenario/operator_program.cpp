#include "cmpc/scenario/operator_program.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "cmpc/math/units.hpp"
#include "cmpc/scenario/command_schedule.hpp"
#include "cmpc/scenario/draws.hpp"

namespace cmpc::scenario {

namespace {

constexpr const char* kTerrainNames[kNumTerrainClasses] = {"flat", "low_friction", "slope", "rough", "debris"};
constexpr const char* kEventNames[kNumOperatorEventTypes] = {
    "speed_change", "turn", "reversal", "stop_at_speed", "switch_at_rest",
    "switch_at_speed", "stand_velocity", "height_change", "push"};

/// A velocity command: heading frame, yaw rate in deg/s (as a scenario file holds it).
struct Velocity {
  double vx = 0.0, vy = 0.0, yaw_dps = 0.0;
};

/// The axis limit a velocity component is measured against (0: the axis is closed).
std::array<double, 3> axis_limits(const GaitEnvelope& e, double ux) {
  return {ux >= 0.0 ? e.vx_max_mps : -e.vx_min_mps, e.vy_max_mps, e.yaw_rate_max_dps};
}

/// The command's share n of the gait's ellipsoid (envelope.hpp): sqrt(sum (v_i / a_i)^2) over the open axes.
double ellipsoid_share(const GaitEnvelope& e, const Velocity& v) {
  const std::array<double, 3> a = axis_limits(e, v.vx);
  const std::array<double, 3> c = {v.vx, v.vy, v.yaw_dps};
  double n2 = 0.0;
  for (int i = 0; i < 3; ++i)
    if (a[i] > 0.0) n2 += (c[i] / a[i]) * (c[i] / a[i]);
  return std::sqrt(n2);
}

/// f u a: the stick direction u (unit, in units of the axis limits) at fraction f of gait e.
Velocity on_ellipsoid(const GaitEnvelope& e, const std::array<double, 3>& u, double f) {
  const std::array<double, 3> a = axis_limits(e, u[0]);
  return {f * u[0] * a[0], f * u[1] * a[1], f * u[2] * a[2]};
}

/// A unit stick direction over the axes in `mask` (bit 0 forward, 1 sideways, 2 yaw): each
/// component uniform in magnitude (forward positive with probability forward_p, the others either
/// way), normalised. A closed axis (limit 0) contributes nothing; all closed: forward.
std::array<double, 3> draw_direction(Draws& d, unsigned mask, const GaitEnvelope& e, double forward_p) {
  std::array<double, 3> u{0.0, 0.0, 0.0};
  const double mag[3] = {0.1 + 0.9 * d.uniform(), 0.1 + 0.9 * d.uniform(), 0.1 + 0.9 * d.uniform()};
  const bool forward = d.chance(forward_p), left = d.chance(0.5), ccw = d.chance(0.5);
  if (mask & 1u) u[0] = forward ? mag[0] : -mag[0];
  if (mask & 2u) u[1] = left ? mag[1] : -mag[1];
  if (mask & 4u) u[2] = ccw ? mag[2] : -mag[2];
  const std::array<double, 3> a = axis_limits(e, u[0]);
  double n2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (a[i] <= 0.0) u[i] = 0.0;
    n2 += u[i] * u[i];
  }
  if (n2 <= 0.0) return {1.0, 0.0, 0.0};
  const double n = std::sqrt(n2);
  return {u[0] / n, u[1] / n, u[2] / n};
}

/// The axes of a speed change: forward alone 35%, sideways alone 15%, forward and sideways 20%,
/// forward and yaw 15%, all three 15%.
unsigned draw_speed_axes(Draws& d) {
  const double r = d.uniform();
  if (r < 0.35) return 1u;
  if (r < 0.50) return 2u;
  if (r < 0.70) return 3u;
  if (r < 0.85) return 5u;
  return 7u;
}

bool at_rest(const OperatorSpec& s, const Velocity& v) {
  return std::abs(v.vx) <= s.rest_mps && std::abs(v.vy) <= s.rest_mps && std::abs(v.yaw_dps) <= s.rest_dps;
}

/// Draws the program's commands and action events.
class Operator {
 public:
  Operator(const Envelope& env, const OperatorSpec& spec, Draws& d, double nominal_height_m, double duration_s)
      : env_(env), s_(spec), d_(d), end_s_(duration_s - spec.quiet_end_s) {
    for (int i = 1; i < kNumGaits; ++i)
      if (env.gaits[i].listed) walking_.push_back(static_cast<GaitId>(i));
    if (walking_.empty()) throw std::invalid_argument("the envelope " + env.file + " lists no gait but stand");
    const GaitEnvelope& st = env.of(GaitId::kStand);
    height_ = std::clamp(nominal_height_m, st.body_height_min_m, std::max(st.body_height_min_m, st.body_height_max_m));
    CommandEntry first;
    first.t_s = 0.0;
    first.gait = GaitId::kStand;
    commands_.push_back(first);
    gaits_ = 1u << static_cast<int>(GaitId::kStand);
  }

  void run() {
    double t = s_.start_s;
    while (t <= end_s_) {
      t = act(t);
      t += d_.uniform(s_.action_gap_s);
    }
  }

  std::vector<CommandEntry> commands_;
  std::vector<OperatorEvent> events_;
  std::uint32_t gaits_ = 0;

 private:
  const GaitEnvelope& env_of(GaitId g) const { return env_.of(g); }
  /// The envelope the velocity command is measured against: the gait's, in stand the stepping gait's.
  const GaitEnvelope& velocity_env() const {
    return gait_ == GaitId::kStand ? env_of(s_.stepping_gait) : env_of(gait_);
  }
  double ramp() { return d_.chance(s_.abrupt) ? 0.0 : d_.uniform(s_.ramp_s); }
  double fraction() { return d_.chance(s_.full_stick) ? 1.0 : d_.uniform(); }

  void event(double t, OperatorEventType type, GaitId from, double size) {
    events_.push_back({t, type, gait_, from, size});
  }
  void command_velocity(double t, const Velocity& v, double ramp_s) {
    CommandEntry c;
    c.t_s = t;
    c.vx_mps = v.vx;
    c.vy_mps = v.vy;
    c.yaw_rate_dps = v.yaw_dps;
    c.ramp_s = ramp_s;
    commands_.push_back(c);
    v_ = v;
  }

  /// One action at t; returns the time it ends (later than t for the two-step actions).
  double act(double t) {
    const bool stand = gait_ == GaitId::kStand;
    const double r = d_.uniform();
    if (stand) {
      const double total = s_.stand_switch + s_.stand_velocity + s_.stand_height;
      if (r * total < s_.stand_switch) return gait_switch(t);
      if (r * total < s_.stand_switch + s_.stand_velocity) return stand_velocity(t);
      return height_change(t);
    }
    const ActionWeights& w = s_.walking;
    const double cuts[] = {w.speed_change, w.turn, w.reversal, w.gait_switch, w.stop_from_top, w.stand_velocity,
                           w.height_change};
    double total = 0.0;
    for (double c : cuts) total += c;
    double x = r * total;
    int k = 0;
    for (; k < 6 && x >= cuts[k]; ++k) x -= cuts[k];
    switch (k) {
      case 0: return speed_change(t, false);
      case 1: return speed_change(t, true);
      case 2: return reversal(t);
      case 3: return gait_switch(t);
      case 4: return stop_from_top(t);
      case 5: return stand_velocity(t);
      default: return height_change(t);
    }
  }

  double speed_change(double t, bool turn) {
    const GaitEnvelope& e = velocity_env();
    std::array<double, 3> u;
    if (turn) {
      // yaw alone or with forward speed, the yaw share at least turn_min_share
      u = draw_direction(d_, d_.chance(0.5) ? 4u : 5u, e, 0.75);
      const double uw = std::abs(u[2]);
      if (uw > 0.0 && uw < s_.turn_min_share) {
        const double k = std::sqrt((1.0 - s_.turn_min_share * s_.turn_min_share) / std::max(1e-12, 1.0 - uw * uw));
        u = {u[0] * k, u[1] * k, std::copysign(s_.turn_min_share, u[2])};
      }
    } else {
      u = draw_direction(d_, draw_speed_axes(d_), e, 0.75);
    }
    const double f = fraction();
    const Velocity v = on_ellipsoid(e, u, f);
    command_velocity(t, v, ramp());
    const bool yaw_closed = e.yaw_rate_max_dps <= 0.0;
    event(t, turn && !yaw_closed ? OperatorEventType::kTurn : OperatorEventType::kSpeedChange, gait_,
          ellipsoid_share(e, v));
    return t;
  }

  double reversal(double t) {
    const GaitEnvelope& e = velocity_env();
    if (ellipsoid_share(e, v_) < s_.reversal_min_fraction) {
      // first a stick to throw back: forward or sideways, at least reversal_min_fraction
      const std::array<double, 3> u = draw_direction(d_, d_.chance(0.7) ? 1u : 2u, e, 0.75);
      const double f = s_.reversal_min_fraction + (1.0 - s_.reversal_min_fraction) * d_.uniform();
      const Velocity v = on_ellipsoid(e, u, f);
      command_velocity(t, v, ramp());
      event(t, OperatorEventType::kSpeedChange, gait_, ellipsoid_share(e, v));
      t += d_.uniform(s_.top_hold_s);
    }
    // the same stick direction thrown to the other side (in units of the axis limits)
    const std::array<double, 3> a = axis_limits(e, v_.vx);
    std::array<double, 3> u = {a[0] > 0 ? -v_.vx / a[0] : 0.0, a[1] > 0 ? -v_.vy / a[1] : 0.0,
                               a[2] > 0 ? -v_.yaw_dps / a[2] : 0.0};
    const std::array<double, 3> back = axis_limits(e, u[0]);
    if (back[0] <= 0.0) u[0] = 0.0;  // a gait that cannot go backward reverses only its other axes
    const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    Velocity v;
    if (n > 1e-9) v = on_ellipsoid(e, {u[0] / n, u[1] / n, u[2] / n}, fraction());
    command_velocity(t, v, 0.0);
    event(t, OperatorEventType::kReversal, gait_, ellipsoid_share(e, v));
    return t;
  }

  /// `stand` with velocity v (zero: a stop); the event says what it was.
  void to_stand(double t, const Velocity& v) {
    const GaitId from = gait_;
    const Velocity before = v_;
    const double before_share = ellipsoid_share(velocity_env(), before);
    gait_ = GaitId::kStand;
    CommandEntry c;
    c.t_s = t;
    c.gait = GaitId::kStand;
    c.vx_mps = v.vx;
    c.vy_mps = v.vy;
    c.yaw_rate_dps = v.yaw_dps;
    const GaitEnvelope& st = env_of(GaitId::kStand);
    const double h = std::clamp(height_, st.body_height_min_m, std::max(st.body_height_min_m, st.body_height_max_m));
    c.body_height_m = height_ = h;  // set at every switch: a height ramp in progress ends here
    commands_.push_back(c);
    v_ = v;
    if (!at_rest(s_, v)) event(t, OperatorEventType::kStandVelocity, from, ellipsoid_share(velocity_env(), v));
    else if (!at_rest(s_, before) && from != GaitId::kStand) event(t, OperatorEventType::kStopAtSpeed, from, before_share);
    else event(t, OperatorEventType::kSwitchAtRest, from, 0.0);
  }

  double gait_switch(double t) {
    // any listed gait but the one commanded, stand included
    std::vector<GaitId> targets;
    if (gait_ != GaitId::kStand) targets.push_back(GaitId::kStand);
    for (GaitId g : walking_)
      if (g != gait_) targets.push_back(g);
    if (targets.empty()) return height_change(t);
    const GaitId target = targets[static_cast<std::size_t>(d_.below(static_cast<int>(targets.size())))];
    if (target == GaitId::kStand) {
      // B: the stick released (70%) or held, the held one on the stepping gait's envelope
      if (d_.chance(0.7)) {
        to_stand(t, Velocity{});
      } else {
        OperatorCommand held;
        held.vx_mps = v_.vx;
        held.vy_mps = v_.vy;
        held.yaw_rate_radps = v_.yaw_dps * kDegToRad;
        const OperatorCommand c = clamp_to_envelope(env_of(s_.stepping_gait), 1.0, held);
        to_stand(t, Velocity{c.vx_mps, c.vy_mps, c.yaw_rate_radps * kRadToDeg});
      }
      return t;
    }
    const GaitId from = gait_;
    const bool rest = at_rest(s_, v_);
    OperatorCommand now;
    now.gait = target;
    now.vx_mps = v_.vx;
    now.vy_mps = v_.vy;
    now.yaw_rate_radps = v_.yaw_dps * kDegToRad;
    now.body_height_m = height_;
    const GaitEnvelope& e = env_of(target);
    const OperatorCommand c = clamp_to_envelope(e, 1.0, now);
    const double before_share = ellipsoid_share(velocity_env(), v_);
    gait_ = target;
    gaits_ |= 1u << static_cast<int>(target);
    CommandEntry entry;
    entry.t_s = t;
    entry.gait = target;
    entry.vx_mps = c.vx_mps;
    entry.vy_mps = c.vy_mps;
    entry.yaw_rate_dps = c.yaw_rate_radps * kRadToDeg;
    entry.body_height_m = height_ = c.body_height_m;
    commands_.push_back(entry);
    v_ = Velocity{c.vx_mps, c.vy_mps, c.yaw_rate_radps * kRadToDeg};
    if (rest) event(t, OperatorEventType::kSwitchAtRest, from, 0.0);
    else event(t, OperatorEventType::kSwitchAtSpeed, from, before_share);
    return t;
  }

  double stop_from_top(double t) {
    const GaitEnvelope& e = velocity_env();
    if (e.vx_max_mps > 0.0) {
      const Velocity v{d_.uniform(s_.top_fraction) * e.vx_max_mps, 0.0, 0.0};
      command_velocity(t, v, d_.uniform(s_.ramp_s));
      event(t, OperatorEventType::kSpeedChange, gait_, ellipsoid_share(e, v));
      t += d_.uniform(s_.top_hold_s);
    }
    to_stand(t, Velocity{});
    return t;
  }

  double stand_velocity(double t) {
    const GaitEnvelope& e = env_of(s_.stepping_gait);
    const std::array<double, 3> u = draw_direction(d_, draw_speed_axes(d_), e, 0.75);
    const Velocity v = on_ellipsoid(e, u, std::max(0.1, fraction()));
    if (gait_ != GaitId::kStand) {
      to_stand(t, v);  // B with the stick held
      return t;
    }
    command_velocity(t, v, ramp());
    event(t, OperatorEventType::kStandVelocity, gait_, ellipsoid_share(e, v));
    return t;
  }

  double height_change(double t) {
    const GaitEnvelope& e = env_of(gait_);
    const double h = d_.uniform(Range{e.body_height_min_m, std::max(e.body_height_min_m, e.body_height_max_m)});
    CommandEntry c;
    c.t_s = t;
    c.body_height_m = h;
    c.ramp_s = d_.uniform(s_.height_ramp_s);
    commands_.push_back(c);
    height_ = h;
    event(t, OperatorEventType::kHeightChange, gait_, h);
    return t;
  }

  const Envelope& env_;
  const OperatorSpec& s_;
  Draws& d_;
  double end_s_;
  std::vector<GaitId> walking_;
  GaitId gait_ = GaitId::kStand;
  Velocity v_;
  double height_ = 0.45;
};

/// The gait commanded at t.
GaitId gait_at(const std::vector<CommandEntry>& commands, double t) {
  GaitId g = GaitId::kStand;
  for (const CommandEntry& c : commands)
    if (c.t_s <= t && c.gait) g = *c.gait;
  return g;
}

/// The commanded path length over [0, duration] (20 Hz samples of the schedule).
double commanded_path_m(const std::vector<CommandEntry>& commands, double duration_s) {
  OperatorCommand initial;
  const CommandSchedule schedule(commands, initial);
  constexpr double kDt = 0.05;
  double path = 0.0;
  for (double t = 0.0; t < duration_s; t += kDt) {
    const OperatorCommand c = schedule.at(t);
    path += std::hypot(c.vx_mps, c.vy_mps) * kDt;
  }
  return path;
}

sim::TerrainSpec make_terrain(const OperatorSpec& s, TerrainClass cls, double reach_m, double& patch_half_m,
                              Draws& d) {
  // every draw taken whatever the class, in a fixed order
  const double flat_mu = d.uniform(s.flat_friction), low_mu = d.uniform(s.low_friction), mu = d.uniform(s.friction);
  const double angle = d.uniform(s.slope_deg), up_first = d.chance(0.5);
  const double ramp_len = d.uniform(s.slope_length_m) * s.length_scale;
  const double level_len = d.uniform(s.slope_level_m) * s.length_scale;
  const double amplitude = d.uniform(s.rough_amplitude_m) * s.length_scale;
  const std::uint64_t seed = d.next() >> 33;
  sim::TerrainSpec t;
  patch_half_m = std::min(reach_m, s.patch_half_max_m * s.length_scale);
  const double half = patch_half_m;
  switch (cls) {
    case TerrainClass::kFlat:
      t.friction = flat_mu;
      break;
    case TerrainClass::kLowFriction:
      t.friction = low_mu;
      break;
    case TerrainClass::kSlope: {
      // a saw-tooth along x: level_len level (the start), ramp, level_len, ramp back, ...,
      // repeating over [-reach, reach]; each ramp returns the height the one before it raised
      t.friction = mu;
      const double period = 2.0 * (ramp_len + level_len);
      const double x0 = 1.0 * s.length_scale;  // the first ramp starts 1 m ahead, the start is level
      const int k0 = -static_cast<int>(std::ceil((reach_m + x0) / period)) - 1;
      const int k1 = static_cast<int>(std::ceil(reach_m / period)) + 1;
      const double sign = up_first ? 1.0 : -1.0;
      for (int k = k0; k <= k1; ++k) {
        const double xs = x0 + k * period;
        sim::TerrainFeature a;
        a.type = sim::TerrainFeatureType::kSlope;
        a.width_m = 2.0 * reach_m + 20.0;
        a.angle_deg = sign * angle;
        a.start_x_m = xs;
        a.length_m = ramp_len;
        sim::TerrainFeature b = a;
        b.angle_deg = -sign * angle;
        b.start_x_m = xs + ramp_len + level_len;
        t.features.push_back(a);
        t.features.push_back(b);
      }
      break;
    }
    case TerrainClass::kRough: {
      t.friction = mu;
      sim::TerrainFeature f;
      f.type = sim::TerrainFeatureType::kRough;
      f.amplitude_m = amplitude;
      f.region_m = {-half, half, -half, half};
      const double side = 2.0 * half;
      f.cell_m = std::max(s.rough_cell_m * s.length_scale, side / std::sqrt(s.rough_max_cells));
      f.feature_m = 0.25 * s.length_scale;
      f.seed = seed;
      t.features.push_back(f);
      break;
    }
    case TerrainClass::kDebris: {
      t.friction = mu;
      sim::TerrainFeature f;
      f.type = sim::TerrainFeatureType::kDebris;
      f.size_m = {s.debris_size_m[0] * s.length_scale, s.debris_size_m[1] * s.length_scale};
      // debris_per_m2 everywhere on the square; the square shrinks to hold at most debris_max_count
      // (every static box costs the simulation time at every step)
      const double density = s.debris_per_m2 / (s.length_scale * s.length_scale);
      patch_half_m = std::min(half, 0.5 * std::sqrt(s.debris_max_count / density));
      f.region_m = {-patch_half_m, patch_half_m, -patch_half_m, patch_half_m};
      f.count = std::min(s.debris_max_count, static_cast<int>(std::lround(density * 4.0 * patch_half_m * patch_half_m)));
      f.seed = seed;
      t.features.push_back(f);
      break;
    }
  }
  return t;
}

}  // namespace

const char* terrain_class_name(TerrainClass c) { return kTerrainNames[static_cast<int>(c)]; }
const char* operator_event_name(OperatorEventType t) { return kEventNames[static_cast<int>(t)]; }

OperatorProgram make_operator_program(const Envelope& env, const OperatorSpec& spec, double robot_mass_kg,
                                      double nominal_height_m, std::uint64_t seed) {
  // three independent streams: the actions, the pushes, the terrain (a change in one leaves the
  // others as they were)
  Draws top(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull);
  Draws actions(top.next()), pushes(top.next()), terrain(top.next());
  OperatorProgram p;
  p.duration_s = top.uniform(spec.duration_s);
  double wsum = 0.0;
  for (double w : spec.terrain_weights) wsum += w;
  double x = top.uniform() * wsum;
  int cls = 0;
  for (; cls < kNumTerrainClasses - 1 && x >= spec.terrain_weights[cls]; ++cls) x -= spec.terrain_weights[cls];
  p.terrain_class = static_cast<TerrainClass>(cls);

  Operator op(env, spec, actions, nominal_height_m, p.duration_s);
  op.run();
  p.commands = std::move(op.commands_);
  p.gaits = op.gaits_;
  p.timeline = std::move(op.events_);

  // pushes: one per equal slot of [start + 1, duration - 1]
  const int count = spec.push_count[0] + pushes.below(spec.push_count[1] - spec.push_count[0] + 1);
  const double lo = spec.start_s + 1.0, hi = p.duration_s - 1.0;
  double push_travel_m = 0.0;
  for (int i = 0; i < count; ++i) {
    const double slot = (hi - lo) / count;
    const double t = lo + slot * (i + pushes.uniform());
    const double dv = pushes.uniform(spec.push_speed_mps);
    const double angle = 2.0 * kPi * pushes.uniform();
    Disturbance dist;
    dist.t_s = t;
    dist.duration_s = spec.push_duration_s;
    const double force = dv * robot_mass_kg / spec.push_duration_s;
    dist.force_N = Vec3(force * std::cos(angle), force * std::sin(angle), 0.0);
    dist.force_in_body_frame = true;
    p.pushes.push_back(dist);
    const GaitId g = gait_at(p.commands, t);
    p.timeline.push_back({t, OperatorEventType::kPush, g, g, dv, angle * kRadToDeg});
    push_travel_m += 1.0;
  }
  std::stable_sort(p.timeline.begin(), p.timeline.end(),
                   [](const OperatorEvent& a, const OperatorEvent& b) { return a.t_s < b.t_s; });
  for (const OperatorEvent& e : p.timeline) p.events |= 1u << static_cast<int>(e.type);

  p.reach_m = 1.2 * commanded_path_m(p.commands, p.duration_s) + push_travel_m + 2.0 * spec.length_scale;
  p.terrain = make_terrain(spec, p.terrain_class, p.reach_m, p.patch_half_m, terrain);
  return p;
}

Scenario apply_operator_program(const Scenario& base, const OperatorProgram& p) {
  Scenario s = base;
  s.duration_s = p.duration_s;
  s.commands = p.commands;
  s.terrain = p.terrain;
  s.disturbances = p.pushes;
  s.expect = Expectations{};
  return s;
}

std::string describe_terrain(const OperatorProgram& p) {
  char buf[200];
  const std::vector<sim::TerrainFeature>& f = p.terrain.features;
  const char* name = terrain_class_name(p.terrain_class);
  if (p.terrain_class == TerrainClass::kSlope && f.size() >= 2) {
    const double level = f[1].start_x_m - f[0].start_x_m - f[0].length_m;
    std::snprintf(buf, sizeof buf, "%s: ramps at %.1f deg (%s first), %.1f m long, %.1f m level between, over +-%.1f m",
                  name, std::abs(f[0].angle_deg), f[0].angle_deg > 0 ? "up" : "down", f[0].length_m, level, p.reach_m);
  } else if (p.terrain_class == TerrainClass::kRough && !f.empty()) {
    std::snprintf(buf, sizeof buf, "%s: %.1f cm heightfield, cells %.3f m, over +-%.1f m (travel bound %.1f m)", name,
                  100.0 * f[0].amplitude_m, f[0].cell_m, p.patch_half_m, p.reach_m);
  } else if (p.terrain_class == TerrainClass::kDebris && !f.empty()) {
    std::snprintf(buf, sizeof buf, "%s: %d boxes of %.0f-%.0f cm over +-%.1f m (travel bound %.1f m)", name, f[0].count,
                  100.0 * f[0].size_m[0], 100.0 * f[0].size_m[1], p.patch_half_m, p.reach_m);
  } else {
    std::snprintf(buf, sizeof buf, "%s", name);
  }
  char mu[40];
  std::snprintf(mu, sizeof mu, "; friction %.3f", p.terrain.friction);
  return std::string(buf) + mu;
}

std::string describe_event(const OperatorEvent& e) {
  char buf[160];
  const std::string from(gait_name(e.from_gait)), to(gait_name(e.gait));
  switch (e.type) {
    case OperatorEventType::kSwitchAtRest:
    case OperatorEventType::kSwitchAtSpeed:
    case OperatorEventType::kStopAtSpeed:
      std::snprintf(buf, sizeof buf, "%6.2f s %s %s -> %s (%.2f of the envelope)", e.t_s, operator_event_name(e.type),
                    from.c_str(), to.c_str(), e.size);
      break;
    case OperatorEventType::kHeightChange:
      std::snprintf(buf, sizeof buf, "%6.2f s %s in %s to %.3f m", e.t_s, operator_event_name(e.type), to.c_str(), e.size);
      break;
    case OperatorEventType::kPush:
      std::snprintf(buf, sizeof buf, "%6.2f s push in %s, %.2f m/s towards %.0f deg (body frame, 0 forward, 90 left)",
                    e.t_s, to.c_str(), e.size, e.direction_deg);
      break;
    default:
      std::snprintf(buf, sizeof buf, "%6.2f s %s in %s (%.2f of the envelope)", e.t_s, operator_event_name(e.type),
                    to.c_str(), e.size);
  }
  return buf;
}

namespace {

template <int N>
std::string set_text(std::uint32_t bits, const char* name_of(int)) {
  std::string s;
  for (int i = 0; i < N; ++i)
    if (bits & (1u << i)) {
      if (!s.empty()) s += '+';
      s += name_of(i);
    }
  return s;
}

template <int N>
bool parse_set(const std::string& text, std::uint32_t& bits, const char* name_of(int)) {
  bits = 0;
  std::stringstream in(text);
  std::string word;
  while (std::getline(in, word, '+')) {
    int i = 0;
    while (i < N && word != name_of(i)) ++i;
    if (i == N) return false;
    bits |= 1u << i;
  }
  return true;
}

const char* gait_text(int i) { return kGaitNames[i].data(); }
const char* event_text(int i) { return kEventNames[i]; }

}  // namespace

std::string gait_set_text(std::uint32_t gaits) { return set_text<kNumGaits>(gaits, gait_text); }
bool parse_gait_set(const std::string& text, std::uint32_t& gaits) { return parse_set<kNumGaits>(text, gaits, gait_text); }
std::string event_set_text(std::uint32_t events) { return set_text<kNumOperatorEventTypes>(events, event_text); }
bool parse_event_set(const std::string& text, std::uint32_t& events) {
  return parse_set<kNumOperatorEventTypes>(text, events, event_text);
}

bool parse_terrain_class(const std::string& text, TerrainClass& c) {
  for (int i = 0; i < kNumTerrainClasses; ++i)
    if (text == kTerrainNames[i]) {
      c = static_cast<TerrainClass>(i);
      return true;
    }
  return false;
}

bool parse_operator_event(const std::string& text, OperatorEventType& t) {
  for (int i = 0; i < kNumOperatorEventTypes; ++i)
    if (text == kEventNames[i]) {
      t = static_cast<OperatorEventType>(i);
      return true;
    }
  return false;
}

}  // namespace cmpc::scenario
