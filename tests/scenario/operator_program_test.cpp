// The random operator's program generator (scenario/operator_program.hpp): deterministic per seed,
// every command inside the envelope, only listed gaits, every terrain class and event type
// reachable in a few hundred seeds, durations and pushes in their ranges, terrain covering the
// travel bound.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "cmpc/config/envelope_file.hpp"
#include "cmpc/math/units.hpp"
#include "cmpc/scenario/command_schedule.hpp"
#include "cmpc/scenario/operator_program.hpp"

namespace cmpc::scenario {
namespace {

const std::string kSource = CMPC_SOURCE_DIR;
constexpr double kMass = 47.4;

Envelope cheetah3_envelope() { return load_envelope(kSource + "/robots/envelopes/cheetah3.yaml", "cheetah3"); }

/// The full command after each entry (the fields persist), at the entry's end (its ramp done).
std::vector<OperatorCommand> commands_after_entries(const OperatorProgram& p) {
  OperatorCommand initial;
  initial.body_height_m = 0.45;
  const CommandSchedule schedule(p.commands, initial);
  std::vector<OperatorCommand> out;
  for (std::size_t i = 0; i < p.commands.size(); ++i) {
    // the entry's targets hold from the end of its ramp to the next entry
    const double next = i + 1 < p.commands.size() ? p.commands[i + 1].t_s : p.duration_s;
    const double t = std::min(next - 1e-6, p.commands[i].t_s + p.commands[i].ramp_s);
    out.push_back(schedule.at(std::max(p.commands[i].t_s, t)));
  }
  return out;
}

bool same_program(const OperatorProgram& a, const OperatorProgram& b) {
  if (a.duration_s != b.duration_s || a.commands.size() != b.commands.size() || a.timeline.size() != b.timeline.size() ||
      a.pushes.size() != b.pushes.size() || a.terrain_class != b.terrain_class || a.gaits != b.gaits ||
      a.events != b.events || a.terrain.friction != b.terrain.friction ||
      a.terrain.features.size() != b.terrain.features.size())
    return false;
  for (std::size_t i = 0; i < a.commands.size(); ++i) {
    const CommandEntry &x = a.commands[i], &y = b.commands[i];
    if (x.t_s != y.t_s || x.gait != y.gait || x.vx_mps != y.vx_mps || x.vy_mps != y.vy_mps ||
        x.yaw_rate_dps != y.yaw_rate_dps || x.body_height_m != y.body_height_m || x.ramp_s != y.ramp_s)
      return false;
  }
  for (std::size_t i = 0; i < a.pushes.size(); ++i)
    if (a.pushes[i].t_s != b.pushes[i].t_s || a.pushes[i].force_N != b.pushes[i].force_N) return false;
  for (std::size_t i = 0; i < a.terrain.features.size(); ++i)
    if (a.terrain.features[i].seed != b.terrain.features[i].seed ||
        a.terrain.features[i].angle_deg != b.terrain.features[i].angle_deg)
      return false;
  return true;
}

TEST(OperatorProgram, DeterministicPerSeed) {
  const Envelope env = cheetah3_envelope();
  const OperatorSpec spec;
  int differ = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const OperatorProgram a = make_operator_program(env, spec, kMass, 0.45, seed);
    const OperatorProgram b = make_operator_program(env, spec, kMass, 0.45, seed);
    EXPECT_TRUE(same_program(a, b)) << "seed " << seed;
    differ += !same_program(a, make_operator_program(env, spec, kMass, 0.45, seed + 1000));
  }
  EXPECT_EQ(differ, 20);
}

TEST(OperatorProgram, CommandsStayInsideTheEnvelopeAndRanges) {
  const Envelope env = cheetah3_envelope();
  const OperatorSpec spec;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    SCOPED_TRACE(seed);
    const OperatorProgram p = make_operator_program(env, spec, kMass, 0.45, seed);
    EXPECT_GE(p.duration_s, 20.0);
    EXPECT_LE(p.duration_s, 40.0);
    ASSERT_FALSE(p.commands.empty());
    EXPECT_EQ(p.commands.front().t_s, 0.0);
    EXPECT_EQ(p.commands.front().gait, GaitId::kStand);
    double last_t = 0.0;
    for (const CommandEntry& c : p.commands) {
      EXPECT_GE(c.t_s, last_t);  // in time order
      last_t = c.t_s;
      EXPECT_LE(c.t_s, p.duration_s - spec.quiet_end_s + spec.top_hold_s[1] + 1e-9);
    }
    for (const OperatorCommand& c : commands_after_entries(p)) {
      ASSERT_TRUE(env.of(c.gait).listed) << gait_name(c.gait);
      // in stand the velocity is the stepping gait's (a standing robot steps in it)
      const GaitEnvelope& ve = c.gait == GaitId::kStand ? env.of(spec.stepping_gait) : env.of(c.gait);
      const OperatorCommand clamped = clamp_to_envelope(ve, 1.0, c);
      EXPECT_NEAR(clamped.vx_mps, c.vx_mps, 1e-9) << gait_name(c.gait);
      EXPECT_NEAR(clamped.vy_mps, c.vy_mps, 1e-9);
      EXPECT_NEAR(clamped.yaw_rate_radps, c.yaw_rate_radps, 1e-9);
      const GaitEnvelope& he = env.of(c.gait);
      EXPECT_GE(c.body_height_m, he.body_height_min_m - 1e-12) << gait_name(c.gait);
      EXPECT_LE(c.body_height_m, he.body_height_max_m + 1e-12) << gait_name(c.gait);
    }
    // pushes: count, times in their window, horizontal, 0.4-1.25 m/s of the whole robot
    EXPECT_GE(static_cast<int>(p.pushes.size()), spec.push_count[0]);
    EXPECT_LE(static_cast<int>(p.pushes.size()), spec.push_count[1]);
    for (const Disturbance& d : p.pushes) {
      EXPECT_GE(d.t_s, spec.start_s + 1.0);
      EXPECT_LE(d.t_s, p.duration_s - 1.0);
      EXPECT_TRUE(d.force_in_body_frame);
      EXPECT_EQ(d.force_N.z(), 0.0);
      const double dv = d.force_N.norm() * d.duration_s / kMass;
      EXPECT_GE(dv, spec.push_speed_mps[0] - 1e-9);
      EXPECT_LE(dv, spec.push_speed_mps[1] + 1e-9);
    }
    // tags agree with the timeline
    std::uint32_t events = 0;
    for (std::size_t i = 0; i < p.timeline.size(); ++i) {
      events |= 1u << static_cast<int>(p.timeline[i].type);
      if (i) {
        EXPECT_GE(p.timeline[i].t_s, p.timeline[i - 1].t_s);
      }
    }
    EXPECT_EQ(events, p.events);
    EXPECT_TRUE(p.gaits & 1u);  // stand
  }
}

TEST(OperatorProgram, EveryTerrainClassAndEventTypeIsReached) {
  const Envelope env = cheetah3_envelope();
  const OperatorSpec spec;
  std::set<int> classes, events, gaits;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const OperatorProgram p = make_operator_program(env, spec, kMass, 0.45, seed);
    classes.insert(static_cast<int>(p.terrain_class));
    for (const OperatorEvent& e : p.timeline) events.insert(static_cast<int>(e.type));
    for (int g = 0; g < kNumGaits; ++g)
      if (p.gaits >> g & 1u) gaits.insert(g);
  }
  EXPECT_EQ(classes.size(), static_cast<std::size_t>(kNumTerrainClasses));
  EXPECT_EQ(events.size(), static_cast<std::size_t>(kNumOperatorEventTypes));
  EXPECT_EQ(gaits.size(), static_cast<std::size_t>(kNumGaits));  // the file lists every gait
}

TEST(OperatorProgram, GaitsTheEnvelopeDoesNotListAreNeverDrawn) {
  Envelope env = cheetah3_envelope();
  for (GaitId g : {GaitId::kFlyingTrot, GaitId::kPace, GaitId::kPronk, GaitId::kGallop, GaitId::kThreeLeg})
    env.gaits[static_cast<int>(g)].listed = false;
  const std::uint32_t allowed = 1u << 0 | 1u << static_cast<int>(GaitId::kTrot) | 1u << static_cast<int>(GaitId::kBound);
  std::uint32_t seen = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    const OperatorProgram p = make_operator_program(env, OperatorSpec{}, kMass, 0.45, seed);
    EXPECT_EQ(p.gaits & ~allowed, 0u) << gait_set_text(p.gaits);
    for (const CommandEntry& c : p.commands)
      if (c.gait) {
        EXPECT_TRUE(allowed >> static_cast<int>(*c.gait) & 1u);
      }
    seen |= p.gaits;
  }
  EXPECT_EQ(seen, allowed);
  // nothing to walk in: a clear error
  for (int g = 1; g < kNumGaits; ++g) env.gaits[g].listed = false;
  EXPECT_THROW(make_operator_program(env, OperatorSpec{}, kMass, 0.45, 1), std::invalid_argument);
}

TEST(OperatorProgram, TerrainCoversTheTravelBound) {
  const Envelope env = cheetah3_envelope();
  const OperatorSpec spec;
  int seen[kNumTerrainClasses] = {};
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    SCOPED_TRACE(seed);
    const OperatorProgram p = make_operator_program(env, spec, kMass, 0.45, seed);
    ++seen[static_cast<int>(p.terrain_class)];
    EXPECT_GT(p.reach_m, 2.0);
    if (p.terrain_class == TerrainClass::kDebris) {
      EXPECT_NEAR(p.patch_half_m, std::min(p.reach_m, 0.5 * std::sqrt(spec.debris_max_count / spec.debris_per_m2)), 1e-9);
    } else {
      EXPECT_NEAR(p.patch_half_m, std::min(p.reach_m, spec.patch_half_max_m), 1e-9);
    }
    const double mu = p.terrain.friction;
    switch (p.terrain_class) {
      case TerrainClass::kFlat:
        EXPECT_TRUE(p.terrain.features.empty());
        EXPECT_GE(mu, spec.flat_friction[0]);
        EXPECT_LE(mu, spec.flat_friction[1]);
        break;
      case TerrainClass::kLowFriction:
        EXPECT_TRUE(p.terrain.features.empty());
        EXPECT_GE(mu, 0.4);
        EXPECT_LE(mu, 0.5);
        break;
      case TerrainClass::kSlope: {
        ASSERT_GE(p.terrain.features.size(), 4u);
        double lo = 1e9, hi = -1e9, net = 0.0;
        for (const sim::TerrainFeature& f : p.terrain.features) {
          EXPECT_EQ(f.type, sim::TerrainFeatureType::kSlope);
          EXPECT_LE(std::abs(f.angle_deg), 15.0);
          EXPECT_GE(f.width_m, 2.0 * p.reach_m);
          lo = std::min(lo, f.start_x_m);
          hi = std::max(hi, f.start_x_m + f.length_m);
          net += std::tan(f.angle_deg * kDegToRad) * f.length_m;
        }
        EXPECT_LE(lo, -p.reach_m);
        EXPECT_GE(hi, p.reach_m);
        EXPECT_NEAR(net, 0.0, 1e-9);  // every ramp up has its ramp down
        // the start is level: the nearest ramp begins 1 m ahead and the one behind ended >= 1.5 m back
        for (const sim::TerrainFeature& f : p.terrain.features)
          EXPECT_TRUE(f.start_x_m >= 1.0 - 1e-9 || f.start_x_m + f.length_m <= -0.5 + 1e-9);
        EXPECT_GE(mu, 0.4);
        EXPECT_LE(mu, 0.8);
        break;
      }
      case TerrainClass::kRough: {
        ASSERT_EQ(p.terrain.features.size(), 1u);
        const sim::TerrainFeature& f = p.terrain.features[0];
        EXPECT_EQ(f.type, sim::TerrainFeatureType::kRough);
        EXPECT_LE(f.amplitude_m, 0.03);
        EXPECT_EQ(f.region_m[1], p.patch_half_m);
        EXPECT_EQ(f.region_m[2], -p.patch_half_m);
        const double cells = (2.0 * p.patch_half_m / f.cell_m + 1) * (2.0 * p.patch_half_m / f.cell_m + 1);
        EXPECT_LE(cells, spec.rough_max_cells * 1.01);
        break;
      }
      case TerrainClass::kDebris: {
        ASSERT_EQ(p.terrain.features.size(), 1u);
        const sim::TerrainFeature& f = p.terrain.features[0];
        EXPECT_EQ(f.type, sim::TerrainFeatureType::kDebris);
        EXPECT_LE(f.count, spec.debris_max_count);
        EXPECT_NEAR(f.count, spec.debris_per_m2 * 4.0 * p.patch_half_m * p.patch_half_m, 1.0);  // the density
        EXPECT_GT(f.count, 0);
        EXPECT_EQ(f.region_m[0], -p.patch_half_m);
        break;
      }
    }
  }
  for (int c = 0; c < kNumTerrainClasses; ++c) EXPECT_GT(seen[c], 10) << terrain_class_name(static_cast<TerrainClass>(c));
  EXPECT_GT(seen[0], seen[1]);  // flat is drawn twice as often
}

// --operator-terrain: weights of 0 leave a class out; the commands and pushes do not change with them.
TEST(OperatorProgram, TerrainWeightsChooseTheClassesAndNothingElse) {
  const Envelope env = cheetah3_envelope();
  OperatorSpec slope_only;
  slope_only.terrain_weights = {0.0, 0.0, 1.0, 0.0, 0.0};
  OperatorSpec debris_only;
  debris_only.terrain_weights = {0.0, 0.0, 0.0, 0.0, 1.0};
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const OperatorProgram a = make_operator_program(env, OperatorSpec{}, kMass, 0.45, seed);
    const OperatorProgram s = make_operator_program(env, slope_only, kMass, 0.45, seed);
    const OperatorProgram d = make_operator_program(env, debris_only, kMass, 0.45, seed);
    EXPECT_EQ(s.terrain_class, TerrainClass::kSlope);
    EXPECT_EQ(d.terrain_class, TerrainClass::kDebris);
    EXPECT_EQ(s.duration_s, a.duration_s);
    EXPECT_EQ(s.commands.size(), a.commands.size());
    EXPECT_EQ(s.timeline.size(), a.timeline.size());
    ASSERT_EQ(s.pushes.size(), a.pushes.size());
    for (std::size_t i = 0; i < a.pushes.size(); ++i) EXPECT_EQ(s.pushes[i].force_N, a.pushes[i].force_N);
  }
}

TEST(OperatorProgram, ApplyReplacesCommandsTerrainPushesAndDuration) {
  const Envelope env = cheetah3_envelope();
  Scenario base;
  base.name = "base";
  base.duration_s = 5.0;
  base.estimator = EstimatorChoice::kKalman;
  base.commands.push_back(CommandEntry{});
  base.disturbances.push_back(Disturbance{});
  base.expect.max_abs_roll_deg = 5.0;
  const OperatorProgram p = make_operator_program(env, OperatorSpec{}, kMass, 0.45, 11);
  const Scenario s = apply_operator_program(base, p);
  EXPECT_EQ(s.duration_s, p.duration_s);
  EXPECT_EQ(s.commands.size(), p.commands.size());
  EXPECT_EQ(s.disturbances.size(), p.pushes.size());
  EXPECT_EQ(s.terrain.friction, p.terrain.friction);
  EXPECT_FALSE(s.expect.max_abs_roll_deg.has_value());
  EXPECT_TRUE(s.expect.no_fall);
  EXPECT_EQ(s.estimator, EstimatorChoice::kKalman);
}

TEST(OperatorProgram, SetTextsRoundTrip) {
  std::uint32_t bits = 0;
  EXPECT_EQ(gait_set_text(0b10000011u), "stand+trot+three_leg");
  EXPECT_TRUE(parse_gait_set("stand+trot+three_leg", bits));
  EXPECT_EQ(bits, 0b10000011u);
  EXPECT_FALSE(parse_gait_set("stand+walk", bits));
  EXPECT_TRUE(parse_event_set(event_set_text(0x1FFu), bits));
  EXPECT_EQ(bits, 0x1FFu);
  TerrainClass c;
  EXPECT_TRUE(parse_terrain_class("debris", c));
  EXPECT_EQ(c, TerrainClass::kDebris);
  EXPECT_FALSE(parse_terrain_class("ice", c));
}

}  // namespace
}  // namespace cmpc::scenario
