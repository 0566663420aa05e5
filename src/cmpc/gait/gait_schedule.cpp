#include "cmpc/gait/gait_schedule.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "cmpc/robot/yaml_fields.hpp"

namespace cmpc {

namespace {

double frac(double x) { return x - std::floor(x); }

std::array<double, kNumLegs> read_four(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsSequence() || node.size() != kNumLegs)
    throw std::invalid_argument(where + ": expected a list of 4 numbers [FR, FL, HR, HL]");
  std::array<double, kNumLegs> v{};
  for (int i = 0; i < kNumLegs; ++i) {
    try {
      v[i] = node[i].as<double>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(where + "[" + std::to_string(i) + "]: expected a number");
    }
  }
  return v;
}

GaitParams gait_from_yaml(const YAML::Node& node, GaitId id, const std::string& where) {
  if (!node.IsMap()) throw std::invalid_argument(where + ": expected a map");
  static const std::set<std::string> known = {"period_s", "horizon_steps", "offsets", "stance_fractions"};
  for (const auto& kv : node) {
    const std::string key = yaml_key_or_invalid(kv.first, where, "period_s, horizon_steps, offsets, stance_fractions");
    if (!known.count(key))
      throw std::invalid_argument(where + "." + key +
                                  ": unknown key (expected period_s, horizon_steps, offsets, stance_fractions)");
  }
  GaitParams g;
  g.id = id;
  try {
    g.period_s = node["period_s"].as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ".period_s: expected a number of seconds");
  }
  try {
    g.horizon_steps = node["horizon_steps"].as<int>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ".horizon_steps: expected an integer");
  }
  g.offsets = read_four(node["offsets"], where + ".offsets");
  g.stance_fractions = read_four(node["stance_fractions"], where + ".stance_fractions");
  if (!(g.period_s > 0.0)) throw std::invalid_argument(where + ".period_s: expected > 0");
  if (g.horizon_steps < 1 || g.horizon_steps > kMaxHorizon)
    throw std::invalid_argument(where + ".horizon_steps: expected 1.." + std::to_string(kMaxHorizon));
  if (g.mpc_dt_s() < 0.01 || g.mpc_dt_s() > 0.1)
    throw std::invalid_argument(where + ": period_s / horizon_steps must be within [0.01, 0.1] s");
  for (int i = 0; i < kNumLegs; ++i) {
    if (!(g.offsets[i] >= 0.0 && g.offsets[i] < 1.0))
      throw std::invalid_argument(where + ".offsets[" + std::to_string(i) + "]: expected a value in [0, 1)");
    if (!(g.stance_fractions[i] >= 0.0 && g.stance_fractions[i] <= 1.0))
      throw std::invalid_argument(where + ".stance_fractions[" + std::to_string(i) + "]: expected a value in [0, 1]");
  }
  return g;
}

}  // namespace

GaitTable gait_table_from_yaml(const YAML::Node& root, const std::string& source) {
  const YAML::Node gaits = root["gaits"];
  if (!gaits || !gaits.IsMap()) throw std::invalid_argument(source + ": gaits: expected a map of gait name to timing");
  GaitTable table;
  std::array<bool, kNumGaits> present{};
  for (const auto& kv : gaits) {
    const std::string name = yaml_key_or_invalid(kv.first, source + ": gaits", "a gait name");
    const std::optional<GaitId> id = parse_gait(name);
    if (!id) throw std::invalid_argument(source + ": gaits." + name + ": unknown gait");
    table[static_cast<int>(*id)] = gait_from_yaml(kv.second, *id, source + ": gaits." + name);
    present[static_cast<int>(*id)] = true;
  }
  for (int i = 0; i < kNumGaits; ++i)
    if (!present[i]) throw std::invalid_argument(source + ": gaits." + std::string(kGaitNames[i]) + ": missing");
  return table;
}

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
