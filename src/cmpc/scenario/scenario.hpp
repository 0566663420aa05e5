#pragma once
// A scenario file (docs/scenarios.md) as data: what to simulate, what to command, what to
// expect. Loaded and validated by src/cmpc/config/scenario_file.hpp; run by runner.hpp.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cmpc/control/controller_factory.hpp"
#include "cmpc/common/gait_id.hpp"
#include "cmpc/math/types.hpp"
#include "cmpc/sim/terrain.hpp"

namespace cmpc::scenario {

struct RobotOverrides {
  double payload_kg = 0.0;
  Vec3 payload_offset_body_m = Vec3::Zero();
  std::optional<double> joint_velocity_limit_radps;  ///< default: the robot file's
  std::optional<double> joint_torque_limit_Nm;  ///< default: the robot file's
  double sensor_noise_scale = 1.0;                   ///< 0: perfect sensors
};

/// One `commands` entry: unspecified fields persist from the previous entries.
struct CommandEntry {
  double t_s = 0.0;
  std::optional<GaitId> gait;
  std::optional<double> vx_mps, vy_mps, yaw_rate_dps, body_height_m, swing_height_m, stance_width_m;
  double ramp_s = 0.0;  ///< linear ramp of the numeric fields from their previous values
};

struct Disturbance {
  double t_s = 0.0;
  double duration_s = 0.1;
  Vec3 force_N = Vec3::Zero();
  Vec3 point_body_m = Vec3::Zero();
  bool force_in_body_frame = false;  ///< `frame: body` (default world)
};

using Range = std::array<double, 2>;

/// Means (and maxima) of the true state over [from_s, to_s]; each present field is a check.
struct WindowExpect {
  double from_s = 0.0, to_s = 0.0;
  std::optional<Range> vx_mps, vy_mps, yaw_rate_dps;  ///< heading frame
  std::optional<Range> z_m;                           ///< trunk COM height, world
  std::optional<Range> height_m;                      ///< trunk COM above the terrain under it
  std::optional<Range> roll_deg, pitch_deg;
  std::optional<double> max_abs_roll_deg, max_abs_pitch_deg;  ///< over the window
  std::optional<Range> airborne_fraction;  ///< fraction of the window with no foot on the ground (a gait with flight: pronk, bound)
};

struct Expectations {
  bool no_fall = true;  ///< a fall fails the run unless the file says `no_fall: false`
  std::optional<double> max_abs_roll_deg, max_abs_pitch_deg;  ///< over the whole run
  std::vector<WindowExpect> windows;
  std::optional<double> min_x_m, max_x_m, min_y_m, max_y_m, min_z_m, max_z_m;  ///< final trunk position
  std::optional<Range> final_yaw_deg;
  std::optional<int> max_mpc_failures;
};

struct Scenario {
  std::string file;             ///< the file it came from
  std::string name;
  std::string description;
  std::string robot;            ///< robots/<robot>.yaml, or a path ending in .yaml (relative to the file)
  std::string robot_path;       ///< resolved
  double duration_s = 0.0;
  std::uint64_t seed = 1;
  EstimatorChoice estimator = EstimatorChoice::kKalman;
  RobotOverrides robot_overrides;
  std::map<std::string, std::string> controller_overrides;  ///< flattened dotted keys
  sim::TerrainSpec terrain;
  bool initial_lying = true;
  std::vector<CommandEntry> commands;
  std::vector<Disturbance> disturbances;
  Expectations expect;
};

}  // namespace cmpc::scenario
