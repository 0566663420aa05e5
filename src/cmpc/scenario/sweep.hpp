#pragma once
// The Monte Carlo robustness sweep (`cmpc sweep`): N seeded variants of one scenario (a random
// push, friction, payload, terrain seeds), run in parallel (one thread per worker, each run with
// its own MuJoCo model and data), summarised as a survival rate with a 95% Wilson interval and the
// worst cases. Variant i depends only on (base seed, i, the sweep spec), so any slice of a sweep
// (--shard) reproduces exactly, and slices merge into the whole (--merge).
//
// Survival: the run completed its duration, did not fall (the fall test of docs/scenarios.md), did not
// diverge and never entered the safe damping mode. The scenario's `expect` is recorded too
// (expect_passed) but is not part of survival.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cmpc/control/envelope.hpp"
#include "cmpc/scenario/operator_program.hpp"
#include "cmpc/scenario/scenario.hpp"

namespace cmpc::scenario {

/// What varies between runs (bit flags).
enum SweepVary : unsigned {
  kVaryPush = 1u << 0,         ///< one push, sideways or frontal, at a random time
  kVaryFriction = 1u << 1,     ///< terrain.friction uniform in friction_range
  kVaryPayload = 1u << 2,      ///< robot_overrides.payload_kg uniform in payload_range_kg
  kVaryTerrainSeed = 1u << 3,  ///< new seeds for every seeded terrain feature (rough, debris)
  kVaryNoise = 1u << 4,        ///< nothing more than every variant's own sensor-noise seed
  kVaryAll = kVaryPush | kVaryFriction | kVaryPayload | kVaryTerrainSeed | kVaryNoise,
  /// the random operator (operator_program.hpp): commands, duration, terrain and pushes drawn
  /// inside the robot's envelope file; combines with noise and payload only (not part of `all`)
  kVaryOperator = 1u << 5,
};

/// Parses "push", "friction,payload", "all", ...; nullopt on an unknown word.
std::optional<unsigned> parse_vary(const std::string& text);
/// "push,friction", "all".
std::string vary_name(unsigned vary);
/// Empty when the flags go together; else why not (operator with push, friction or terrain_seed).
std::string vary_conflict(unsigned vary);

struct SweepSpec {
  unsigned vary = kVaryPush;
  int runs = 10;                        ///< total variants of the whole sweep
  std::uint64_t seed = 1;               ///< base seed (default: the scenario's)
  double push_speed_mps = 1.2;          ///< largest push: the impulse that gives the whole robot this speed
  double push_duration_s = 0.1;
  std::optional<Range> push_window_s;   ///< push time range; default: settled trot to 1.5 s before the end
  Range friction_range{0.4, 0.8};
  Range payload_range_kg{0.0, 10.0};
  OperatorSpec operator_spec;           ///< --vary operator
};

/// What a variant needs of the robot: its mass (the pushes), its nominal height and, for --vary
/// operator, its envelope.
struct SweepRobot {
  double mass_kg = 0.0;
  double nominal_body_height_m = 0.45;
  Envelope envelope;  ///< not present unless --vary operator
};
/// The base scenario's robot for this sweep. --vary operator without an envelope file for the
/// robot (its robot file's `envelope:` key) throws std::invalid_argument naming the robot file.
SweepRobot load_sweep_robot(const Scenario& base, const SweepSpec& spec);

/// A random-operator run's tags (runs.csv's op_* columns).
struct OperatorTags {
  TerrainClass terrain = TerrainClass::kFlat;
  std::uint32_t gaits = 0;   ///< OperatorProgram::gaits
  std::uint32_t events = 0;  ///< OperatorProgram::events
  int pushes = 0;
  double duration_s = 0.0;
};

/// One variant: everything a run changes in the scenario. Unset fields keep the scenario's values.
struct Variant {
  int index = 0;
  std::uint64_t seed = 0;               ///< the run's seed (sensor noise) and the source of the draws
  bool push = false;
  double push_t_s = 0.0;
  double push_impulse_Ns = 0.0;
  std::string push_direction;           ///< front, back, left, right (body frame)
  Vec3 push_force_body_N = Vec3::Zero();
  std::optional<double> friction;
  std::optional<double> payload_kg;
  std::optional<std::uint64_t> terrain_seed;
  std::optional<OperatorTags> op;               ///< --vary operator: what the program holds
  std::optional<OperatorProgram> program;       ///< ... and the program itself (not in runs.csv)
};

/// Variant `index` of the sweep (deterministic). `robot.mass_kg` sizes the largest push.
Variant make_variant(const Scenario& base, const SweepSpec& spec, int index, const SweepRobot& robot);
/// The same without --vary operator (throws std::invalid_argument with it: it needs the envelope).
Variant make_variant(const Scenario& base, const SweepSpec& spec, int index, double robot_mass_kg);
/// The scenario with the variant applied.
Scenario apply_variant(const Scenario& base, const Variant& v);

/// One run's outcome: a row of runs.csv.
struct RunRecord {
  Variant variant;
  bool survived = false, completed = false, fell = false, diverged = false, safe_mode = false;
  bool expect_passed = false;
  bool error = false;            ///< the run threw (message in fall_reason)
  double fall_time_s = 0.0;
  std::string fall_reason;
  double max_abs_roll_deg = 0.0, max_abs_pitch_deg = 0.0;
  int mpc_failures = 0, mpc_qp_failures = 0, mpc_overruns = 0;
  double wall_time_s = 0.0;
  /// A random-operator run that did not survive: the last event of its timeline at or before the
  /// fall (or the safe mode), its gait and how long before the fall it came.
  std::optional<OperatorEvent> fall_event;
  double fall_event_before_s = 0.0;
};

struct Interval {
  double lo = 0.0, hi = 1.0;
};
/// Wilson score interval of a binomial proportion (z = 1.96: 95%). n = 0 gives [0, 1].
Interval wilson_interval(int successes, int n, double z = 1.959963984540054);

/// Slice `index` (0-based) of `count` of the runs [0, runs): contiguous, sizes differ by <= 1.
std::array<int, 2> shard_range(int runs, int index, int count);

/// One row of the survival table: the runs of a group (a gait, a terrain class, an event type).
struct SurvivalRow {
  std::string group;  ///< overall, gait, terrain, event
  std::string name;   ///< "all", the gait, the class, the event type
  int survived = 0, runs = 0;
  Interval ci;
};
/// Survival overall and, over the random-operator runs, per gait (the runs that commanded it), per
/// terrain class and per event type (the runs that hold one), each with its Wilson interval. Groups
/// with no run are left out; the terrain rows add up to the operator runs.
std::vector<SurvivalRow> survival_table(const std::vector<RunRecord>& records);

/// Worst first: runs that did not survive (earliest failure first), then by max |roll|, |pitch|.
std::vector<RunRecord> worst_cases(std::vector<RunRecord> records, std::size_t count);

/// runs.csv: one header line, one row per run, in index order.
void write_runs_csv(const std::string& path, const std::vector<RunRecord>& records);
/// Reads a runs.csv written by write_runs_csv; throws std::runtime_error naming file and line.
std::vector<RunRecord> read_runs_csv(const std::string& path);

/// Everything a sweep (or one shard of it) was run with, kept in DIR/sweep.json so shards can be
/// checked to belong together before a merge.
struct SweepMeta {
  std::string scenario_file;
  std::string scenario_name;
  std::vector<std::string> sets;   ///< --set assignments
  SweepSpec spec;
  int shard_index = 0, shard_count = 1;
  int merged_slices = 0;           ///< 0: written by a sweep; K: by a merge of K slices (sweep.json's merged_slices)
};
/// With records: also the survival table of those runs (sweep.json's `survival`).
void write_sweep_meta(const std::string& path, const SweepMeta& meta, const std::vector<RunRecord>* records = nullptr);
SweepMeta read_sweep_meta(const std::string& path);

struct SweepOptions {
  int jobs = 1;                    ///< worker threads
  std::string out_dir;             ///< empty: no files; else DIR/runs.csv, DIR/sweep.json, DIR/runs/<i>/
  double log_hz = 10.0;            ///< log.csv rate of each run (DIR/runs/<i>/)
  /// Called after each finished run (from the calling thread's perspective: under a lock).
  std::function<void(const RunRecord&, int done, int total)> progress;
};

/// Runs variants [first, last) of the sweep on `base`; returns the records in index order.
std::vector<RunRecord> run_sweep(const Scenario& base, const SweepSpec& spec, int first, int last,
                                 const SweepOptions& options);

}  // namespace cmpc::scenario
