#pragma once
// The gaits the controller knows by name (docs/scenarios.md); their timings are data in
// config/gaits.yaml. On the ground floor (src/cmpc/common): the operator's command names a gait,
// and every stage may read it without depending on the gait scheduler.
#include <array>
#include <optional>
#include <string_view>

namespace cmpc {

enum class GaitId : int { kStand = 0, kTrot, kFlyingTrot, kPace, kBound, kPronk, kGallop, kThreeLeg };
inline constexpr int kNumGaits = 8;

inline constexpr std::array<std::string_view, kNumGaits> kGaitNames = {
    "stand", "trot", "flying_trot", "pace", "bound", "pronk", "gallop", "three_leg"};

inline constexpr std::string_view gait_name(GaitId g) { return kGaitNames[static_cast<int>(g)]; }

/// The gait with this name, or nullopt for an unknown name.
inline std::optional<GaitId> parse_gait(std::string_view name) {
  for (int i = 0; i < kNumGaits; ++i)
    if (kGaitNames[i] == name) return static_cast<GaitId>(i);
  return std::nullopt;
}

}  // namespace cmpc
