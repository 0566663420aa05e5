#pragma once
// What a scenario run measures (runner.hpp), as typed data: outcome, fall, divergence, the true
// state's extremes and window means, the MPC's solve times and failure counts, the safety guard's
// counters, the estimator's errors against the truth, the final state and the `expect` checks.
// summary.json is written from this (run_outputs.hpp); `cmpc sweep` reads it directly.
//
// Angles in degrees where the name says _deg (as the scenario file's `expect`), velocities in the
// heading frame (yaw only) where they are vx/vy, positions in the world frame.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cmpc/control/controller_factory.hpp"
#include "cmpc/control/io.hpp"
#include "cmpc/scenario/scenario.hpp"

namespace cmpc::scenario {

/// One `expect` check.
struct CheckResult {
  enum class Kind {
    kNumber,  ///< a measured quantity (value; none when the window had no samples)
    kFlag,    ///< no_fall: value 1 held (did not fall), 0 fell
    kCount,   ///< max_mpc_failures: the count
  };
  std::string name;              ///< e.g. "max_abs_roll_deg", "windows[0].vx_mps"
  bool passed = false;
  Kind kind = Kind::kNumber;
  std::optional<double> value;   ///< what was measured
  std::string expected;          ///< e.g. "<= 10", "in [0.9, 1.1]"
};

/// Means (and maxima) of the true state over one `expect` window [from_s, to_s]; the means are 0
/// when samples is 0.
struct WindowMetrics {
  double from_s = 0.0, to_s = 0.0;
  int samples = 0;                      ///< ticks inside the window
  double vx_mps = 0.0, vy_mps = 0.0, yaw_rate_dps = 0.0;
  double z_m = 0.0;                     ///< trunk COM height, world
  double height_m = 0.0;                ///< trunk COM above the terrain under it
  double roll_deg = 0.0, pitch_deg = 0.0;
  double max_abs_roll_deg = 0.0, max_abs_pitch_deg = 0.0;
  double airborne_fraction = 0.0;       ///< fraction of the ticks with no foot on the ground (true contacts)
};

/// The MPC's updates over the run.
struct MpcMetrics {
  std::vector<double> solve_us;   ///< wall-clock time of every update (build + solve), in order
  std::vector<double> solve_t_s;  ///< when each ran (simulated time)
  /// Percentiles of solve_us (math/percentile.hpp); none when there was no update.
  std::optional<double> solve_us_median, solve_us_p99, solve_us_max;
  int failures = 0;       ///< updates whose status was not ok
  int qp_failures = 0;    ///< the controller's counter (telemetry) at the end
  int overruns = 0;       ///< the controller's counter (telemetry) at the end
};

/// The safety guard's record.
struct SafetyMetrics {
  std::optional<double> safe_mode_time_s;  ///< when the damping-only mode began; none: never
  SafetyCounters counters;                 ///< the guard's counters at the end
};

/// The estimate against the truth, over the ticks after the stand-up; none without such ticks.
struct EstimatorMetrics {
  EstimatorChoice kind = EstimatorChoice::kKalman;
  int samples = 0;
  std::optional<double> velocity_rms_error_mps, height_rms_error_m, orientation_rms_error_deg;
  std::optional<double> distance_travelled_m;  ///< true x-y path length
  std::optional<double> position_drift_m;      ///< change of the x-y position error, start to end
  std::optional<double> position_drift_per_m;  ///< drift / distance, when the distance is >= 0.5 m
};

struct RunMetrics {
  std::string scenario, description;
  std::uint64_t seed = 0;
  bool completed = false;   ///< reached duration_s (no divergence, no early stop after a fall)
  bool fell = false;
  double fall_time_s = 0.0;
  std::string fall_reason;  ///< "" when it did not fall
  bool diverged = false;
  double sim_time_s = 0.0;  ///< simulated time reached (the last good tick's after a divergence)
  double wall_time_s = 0.0, realtime_factor = 0.0;
  double max_abs_roll_deg = 0.0, max_abs_pitch_deg = 0.0;
  double peak_vx_mps = 0.0, peak_vy_mps = 0.0, peak_yaw_rate_dps = 0.0;  ///< largest |value|
  std::vector<WindowMetrics> windows;  ///< one per expect window
  MpcMetrics mpc;
  SafetyMetrics safety;
  EstimatorMetrics estimator;
  BodyState final_state;    ///< the true state at the end (before the step that diverged)
  std::vector<CheckResult> checks;
  bool passed = false;      ///< completed (or fell and no_fall not required) and every check held
  std::vector<std::string> warnings;  ///< MuJoCo's
  std::vector<std::string> model_warnings;  ///< the controller's model against the robot (control/model_check.hpp)
  /// The true robot's largest joint torque and speed limits (over [ab/ad, hip, knee]; the plots' lines).
  double joint_torque_limit_Nm = 0.0, joint_velocity_limit_radps = 0.0;
  std::vector<Disturbance> disturbances;  ///< the scenario's pushes (for the plots)
};

}  // namespace cmpc::scenario
