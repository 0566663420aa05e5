// The robustness sweep's pieces: Wilson intervals, shards, seeded variants, runs.csv.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "cmpc/config/scenario_file.hpp"
#include "cmpc/scenario/sweep.hpp"

namespace cmpc::scenario {
namespace {

const std::string kSource = CMPC_SOURCE_DIR;

TEST(Sweep, WilsonIntervalMatchesReferenceValues) {
  // reference values: Wilson score interval, z = 1.96
  Interval a = wilson_interval(5, 10);
  EXPECT_NEAR(a.lo, 0.2366, 1e-4);
  EXPECT_NEAR(a.hi, 0.7634, 1e-4);
  Interval b = wilson_interval(10, 10);
  EXPECT_NEAR(b.lo, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(b.hi, 1.0);
  Interval c = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(c.lo, 0.0);
  EXPECT_NEAR(c.hi, 0.2775, 1e-4);
  Interval d = wilson_interval(196, 200);
  EXPECT_NEAR(d.lo, 0.9497, 1e-4);
  EXPECT_NEAR(d.hi, 0.9922, 1e-4);
  Interval e = wilson_interval(0, 0);
  EXPECT_EQ(e.lo, 0.0);
  EXPECT_EQ(e.hi, 1.0);
}

TEST(Sweep, ShardsPartitionTheRuns) {
  for (int runs : {1, 7, 200})
    for (int count : {1, 3, 8}) {
      int next = 0;
      for (int i = 0; i < count; ++i) {
        const auto [lo, hi] = shard_range(runs, i, count);
        EXPECT_EQ(lo, next);
        EXPECT_LE(hi - lo, runs / count + 1);
        next = hi;
      }
      EXPECT_EQ(next, runs);
    }
}

TEST(Sweep, ParsesVary) {
  EXPECT_EQ(parse_vary("push"), kVaryPush);
  EXPECT_EQ(parse_vary("friction,payload"), kVaryFriction | kVaryPayload);
  EXPECT_EQ(parse_vary("all"), kVaryAll);
  EXPECT_FALSE(parse_vary("wind"));
  EXPECT_EQ(parse_vary("operator,noise"), kVaryOperator | kVaryNoise);
  EXPECT_EQ(vary_name(kVaryOperator | kVaryPayload), "payload,operator");
  EXPECT_EQ(*parse_vary(vary_name(kVaryOperator)), kVaryOperator);
  EXPECT_EQ(vary_conflict(kVaryOperator | kVaryNoise | kVaryPayload), "");
  EXPECT_NE(vary_conflict(kVaryOperator | kVaryPush), "");
  EXPECT_NE(vary_conflict(kVaryOperator | kVaryAll), "");
  EXPECT_EQ(vary_conflict(kVaryAll), "");
  EXPECT_FALSE(parse_vary(""));
  EXPECT_EQ(vary_name(kVaryFriction | kVaryPayload), "friction,payload");
  EXPECT_EQ(vary_name(kVaryAll), "all");
}

TEST(Sweep, VariantsAreSeededReproducibleAndInRange) {
  const Scenario base = load_scenario(kSource + "/scenarios/trot_forward.yaml");
  SweepSpec spec;
  spec.vary = kVaryAll;
  spec.seed = 7;
  const double mass = 47.4;
  std::set<std::uint64_t> seeds;
  std::set<std::string> directions;
  for (int i = 0; i < 200; ++i) {
    const Variant v = make_variant(base, spec, i, mass);
    const Variant again = make_variant(base, spec, i, mass);
    EXPECT_EQ(v.seed, again.seed);
    EXPECT_EQ(v.push_t_s, again.push_t_s);
    EXPECT_EQ(v.push_force_body_N, again.push_force_body_N);
    seeds.insert(v.seed);
    directions.insert(v.push_direction);
    EXPECT_GE(v.push_t_s, 4.0);  // trot_forward: the ramp ends at 3.5 s
    EXPECT_LE(v.push_t_s, 7.5);
    EXPECT_GE(v.push_impulse_Ns, 0.0);
    EXPECT_LE(v.push_impulse_Ns, 1.2 * mass + 1e-9);
    EXPECT_NEAR(v.push_force_body_N.norm() * spec.push_duration_s, v.push_impulse_Ns, 1e-9);
    ASSERT_TRUE(v.friction && v.payload_kg && v.terrain_seed);
    EXPECT_GE(*v.friction, 0.4);
    EXPECT_LE(*v.friction, 0.8);
    EXPECT_GE(*v.payload_kg, 0.0);
    EXPECT_LE(*v.payload_kg, 10.0);
    // the push does not depend on what else varies
    SweepSpec push_only = spec;
    push_only.vary = kVaryPush;
    const Variant p = make_variant(base, push_only, i, mass);
    EXPECT_EQ(p.push_t_s, v.push_t_s);
    EXPECT_FALSE(p.friction.has_value());
  }
  EXPECT_GT(seeds.size(), 195u);
  EXPECT_EQ(directions.size(), 4u);
  spec.seed = 8;
  EXPECT_NE(make_variant(base, spec, 0, mass).seed, make_variant(base, SweepSpec{}, 0, mass).seed);
}

TEST(Sweep, ApplyVariantChangesTheScenario) {
  const Scenario base = load_scenario(kSource + "/scenarios/trot_forward.yaml");
  SweepSpec spec;
  spec.vary = kVaryAll;
  const Variant v = make_variant(base, spec, 3, 47.4);
  const Scenario s = apply_variant(base, v);
  ASSERT_EQ(s.disturbances.size(), base.disturbances.size() + 1);
  EXPECT_TRUE(s.disturbances.back().force_in_body_frame);
  EXPECT_NEAR(s.disturbances.back().duration_s, 0.1, 1e-9);
  EXPECT_EQ(s.terrain.friction, *v.friction);
  EXPECT_EQ(s.robot_overrides.payload_kg, *v.payload_kg);
  EXPECT_EQ(s.seed, v.seed);
}

TEST(Sweep, RunsCsvRoundTripsAndRejectsGarbage) {
  const Scenario base = load_scenario(kSource + "/scenarios/trot_forward.yaml");
  SweepSpec spec;
  spec.vary = kVaryPush | kVaryPayload;
  std::vector<RunRecord> records(3);
  for (int i = 0; i < 3; ++i) {
    records[i].variant = make_variant(base, spec, i, 47.4);
    records[i].survived = i != 1;
    records[i].completed = true;
    records[i].fell = i == 1;
    records[i].fall_time_s = 5.25;
    records[i].fall_reason = i == 1 ? "roll over 60 deg, then more" : "";
    records[i].max_abs_roll_deg = 3.5 + i;
    records[i].mpc_qp_failures = i;
  }
  const std::string path = (std::filesystem::temp_directory_path() / "cmpc_sweep_test_runs.csv").string();
  write_runs_csv(path, records);
  {
    std::ifstream in(path);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header,  // the columns of runs.csv, in order (scripts and --merge read them)
              "index,seed,push_t_s,push_impulse_Ns,push_direction,push_fx_body_N,push_fy_body_N,friction,payload_kg,"
              "terrain_seed,survived,completed,fell,fall_time_s,fall_reason,diverged,safe_mode,expect_passed,error,"
              "max_abs_roll_deg,max_abs_pitch_deg,mpc_failures,mpc_qp_failures,mpc_overruns,wall_time_s,"
              "duration_s,op_terrain,op_gaits,op_events,op_pushes,fall_event,fall_event_gait,fall_event_t_s,"
              "fall_event_before_s");
  }
  const std::vector<RunRecord> back = read_runs_csv(path);
  ASSERT_EQ(back.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].variant.index, i);
    EXPECT_EQ(back[i].variant.seed, records[i].variant.seed);
    EXPECT_NEAR(back[i].variant.push_impulse_Ns, records[i].variant.push_impulse_Ns, 1e-6);
    EXPECT_NEAR(*back[i].variant.payload_kg, *records[i].variant.payload_kg, 1e-6);
    EXPECT_FALSE(back[i].variant.friction.has_value());
    EXPECT_EQ(back[i].survived, records[i].survived);
    EXPECT_EQ(back[i].mpc_qp_failures, i);
    EXPECT_EQ(back[i].fell, records[i].fell);
    EXPECT_EQ(back[i].fall_time_s, i == 1 ? 5.25 : 0.0);  // only a fall has a time
    EXPECT_EQ(back[i].variant.push_direction, records[i].variant.push_direction);
    EXPECT_EQ(back[i].max_abs_roll_deg, records[i].max_abs_roll_deg);
  }
  EXPECT_EQ(back[1].fall_reason, "roll over 60 deg; then more");
  const auto worst = worst_cases(back, 2);
  ASSERT_EQ(worst.size(), 2u);
  EXPECT_EQ(worst[0].variant.index, 1);  // the failure first
  EXPECT_EQ(worst[1].variant.index, 2);  // then the largest roll
  {
    std::FILE* f = std::fopen(path.c_str(), "a");
    std::fputs("3,1,2\n", f);
    std::fclose(f);
  }
  EXPECT_THROW(read_runs_csv(path), std::runtime_error);
  std::filesystem::remove(path);
}

// sweep.json round-trips; merged_slices (written by a merge) is absent from a sweep's own
// sweep.json and reads back as 0, so older sweep.json files still read.
TEST(Sweep, SweepMetaRoundTripsWithAndWithoutMergedSlices) {
  SweepMeta meta;
  meta.scenario_file = "scenarios/stand.yaml";
  meta.scenario_name = "stand";
  meta.sets = {"duration_s=2.5"};
  meta.spec.runs = 32;
  meta.spec.vary = kVaryPush | kVaryFriction;
  meta.spec.seed = 7;
  meta.spec.push_window_s = Range{0.8, 1.2};
  meta.shard_index = 2;
  meta.shard_count = 4;
  const std::string path = (std::filesystem::temp_directory_path() / "cmpc_sweep_test_sweep.json").string();
  write_sweep_meta(path, meta);
  EXPECT_FALSE(nlohmann::json::parse(std::ifstream(path)).contains("merged_slices"));
  SweepMeta back = read_sweep_meta(path);
  EXPECT_EQ(back.merged_slices, 0);
  EXPECT_EQ(back.shard_index, 2);
  EXPECT_EQ(back.shard_count, 4);
  EXPECT_EQ(back.sets, meta.sets);
  EXPECT_EQ(back.spec.vary, meta.spec.vary);
  EXPECT_EQ(back.spec.push_window_s, meta.spec.push_window_s);
  meta.shard_index = 0;
  meta.shard_count = 1;
  meta.merged_slices = 4;
  write_sweep_meta(path, meta);
  back = read_sweep_meta(path);
  EXPECT_EQ(back.merged_slices, 4);
  EXPECT_EQ(back.shard_count, 1);
  std::filesystem::remove(path);
}

// A sweep without an output folder writes nothing and records what the same sweep with one
// records (and writes in DIR/runs/<i>/summary.json).
TEST(Sweep, RunsWithoutFilesAsWithThem) {
  const Scenario base =
      load_scenario(kSource + "/scenarios/stand.yaml", {"duration_s=1.5", "initial=standing", "expect={}"});
  SweepSpec spec;
  spec.runs = 2;
  spec.push_window_s = Range{0.5, 0.8};
  SweepOptions quiet;
  const std::vector<RunRecord> a = run_sweep(base, spec, 0, 2, quiet);
  SweepOptions files;
  files.out_dir = (std::filesystem::temp_directory_path() / "cmpc_sweep_test_files").string();
  std::filesystem::remove_all(files.out_dir);
  const std::vector<RunRecord> b = run_sweep(base, spec, 0, 2, files);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    EXPECT_FALSE(a[i].error) << a[i].fall_reason;
    EXPECT_EQ(a[i].survived, b[i].survived);
    EXPECT_EQ(a[i].fell, b[i].fell);
    EXPECT_EQ(a[i].max_abs_roll_deg, b[i].max_abs_roll_deg);
    EXPECT_EQ(a[i].max_abs_pitch_deg, b[i].max_abs_pitch_deg);
    EXPECT_EQ(a[i].mpc_failures, b[i].mpc_failures);
    std::ifstream in(files.out_dir + "/runs/" + std::to_string(i) + "/summary.json");
    ASSERT_TRUE(in) << "no summary.json of run " << i;
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["max_abs_roll_deg"].get<double>(), b[i].max_abs_roll_deg);
  }
  std::filesystem::remove_all(files.out_dir);
}

// --vary operator: the program is drawn from the robot's envelope, the variant's seed and friction
// are those of the other variants' draws, the scenario takes the program's commands and terrain.
TEST(Sweep, OperatorVariantsCarryTheirProgramAndTags) {
  const Scenario base = load_scenario(kSource + "/scenarios/trot_forward.yaml");
  SweepSpec spec;
  spec.vary = kVaryOperator;
  const SweepRobot robot = load_sweep_robot(base, spec);
  ASSERT_TRUE(robot.envelope.present());
  EXPECT_THROW(make_variant(base, spec, 0, robot.mass_kg), std::invalid_argument);  // no envelope
  SweepSpec noise = spec;
  noise.vary = kVaryNoise;
  for (int i = 0; i < 5; ++i) {
    const Variant v = make_variant(base, spec, i, robot);
    ASSERT_TRUE(v.program && v.op);
    EXPECT_EQ(v.seed, make_variant(base, noise, i, robot).seed);  // the same run seeds as --vary noise
    EXPECT_EQ(v.op->gaits, v.program->gaits);
    EXPECT_EQ(v.op->duration_s, v.program->duration_s);
    EXPECT_EQ(*v.friction, v.program->terrain.friction);
    const Scenario s = apply_variant(base, v);
    EXPECT_EQ(s.duration_s, v.program->duration_s);
    EXPECT_EQ(s.commands.size(), v.program->commands.size());
    EXPECT_EQ(s.disturbances.size(), v.program->pushes.size());
    EXPECT_EQ(s.seed, v.seed);
    EXPECT_EQ(s.initial_lying, base.initial_lying);
  }
  // a robot without an envelope file cannot be driven by the random operator
  const std::string no_envelope = (std::filesystem::temp_directory_path() / "cmpc_no_envelope.yaml").string();
  {
    std::ifstream in(kSource + "/robots/mini_cheetah.yaml");
    std::ofstream out(no_envelope);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("envelope:", 0) != 0) out << line << "\n";
  }
  const Scenario mini = load_scenario(kSource + "/scenarios/mini_cheetah/trot_forward.yaml", {"robot=" + no_envelope});
  try {
    load_sweep_robot(mini, spec);
    FAIL() << "no error for a robot without an envelope file";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no envelope file"), std::string::npos) << e.what();
  }
}

// The survival table: per terrain the rows add up to the operator runs; a run counts for every gait
// and event type it holds; runs.csv keeps the tags and the last event before a fall.
TEST(Sweep, SurvivalTableAddsUpAndTagsRoundTrip) {
  std::vector<RunRecord> records(7);
  const TerrainClass classes[7] = {TerrainClass::kFlat, TerrainClass::kFlat, TerrainClass::kSlope,
                                   TerrainClass::kRough, TerrainClass::kDebris, TerrainClass::kLowFriction,
                                   TerrainClass::kFlat};
  for (int i = 0; i < 7; ++i) {
    RunRecord& r = records[i];
    r.variant.index = i;
    r.variant.op = OperatorTags{};
    r.variant.op->terrain = classes[i];
    r.variant.op->gaits = 1u | (i % 2 ? 1u << static_cast<int>(GaitId::kBound) : 1u << static_cast<int>(GaitId::kTrot));
    r.variant.op->events = 1u << static_cast<int>(OperatorEventType::kPush) |
                           (i < 3 ? 1u << static_cast<int>(OperatorEventType::kReversal) : 0u);
    r.variant.op->pushes = i % 3;
    r.variant.op->duration_s = 20.0 + i;
    r.survived = i != 1 && i != 4;
    r.completed = true;
    r.fell = !r.survived;
    if (r.fell) {
      r.fall_time_s = 12.5;
      r.fall_event = OperatorEvent{11.0, OperatorEventType::kReversal, GaitId::kBound, GaitId::kBound, 0.9};
      r.fall_event_before_s = 1.5;
    }
  }
  const std::vector<SurvivalRow> rows = survival_table(records);
  auto row = [&](const std::string& group, const std::string& name) -> const SurvivalRow* {
    for (const SurvivalRow& r : rows)
      if (r.group == group && r.name == name) return &r;
    return nullptr;
  };
  ASSERT_TRUE(row("overall", "all"));
  EXPECT_EQ(row("overall", "all")->runs, 7);
  EXPECT_EQ(row("overall", "all")->survived, 5);
  int terrain_runs = 0, terrain_survived = 0;
  for (const SurvivalRow& r : rows)
    if (r.group == "terrain") terrain_runs += r.runs, terrain_survived += r.survived;
  EXPECT_EQ(terrain_runs, 7);
  EXPECT_EQ(terrain_survived, 5);
  ASSERT_TRUE(row("terrain", "flat"));
  EXPECT_EQ(row("terrain", "flat")->runs, 3);
  EXPECT_EQ(row("terrain", "flat")->survived, 2);
  EXPECT_EQ(row("gait", "stand")->runs, 7);
  EXPECT_EQ(row("gait", "bound")->runs, 3);     // i = 1, 3, 5
  EXPECT_EQ(row("gait", "bound")->survived, 2);
  EXPECT_EQ(row("gait", "trot")->runs, 4);
  EXPECT_EQ(row("event", "reversal")->runs, 3);
  EXPECT_EQ(row("event", "reversal")->survived, 2);
  EXPECT_EQ(row("event", "push")->runs, 7);
  EXPECT_FALSE(row("gait", "gallop"));          // no run used it
  const Interval ci = wilson_interval(2, 3);
  EXPECT_EQ(row("terrain", "flat")->ci.lo, ci.lo);

  const std::string path = (std::filesystem::temp_directory_path() / "cmpc_sweep_test_op_runs.csv").string();
  write_runs_csv(path, records);
  const std::vector<RunRecord> back = read_runs_csv(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    SCOPED_TRACE(i);
    ASSERT_TRUE(back[i].variant.op);
    EXPECT_EQ(back[i].variant.op->terrain, classes[i]);
    EXPECT_EQ(back[i].variant.op->gaits, records[i].variant.op->gaits);
    EXPECT_EQ(back[i].variant.op->events, records[i].variant.op->events);
    EXPECT_EQ(back[i].variant.op->pushes, records[i].variant.op->pushes);
    EXPECT_EQ(back[i].variant.op->duration_s, records[i].variant.op->duration_s);
    EXPECT_EQ(back[i].fall_event.has_value(), records[i].fall_event.has_value());
  }
  EXPECT_EQ(back[4].fall_event->type, OperatorEventType::kReversal);
  EXPECT_EQ(back[4].fall_event->gait, GaitId::kBound);
  EXPECT_EQ(back[4].fall_event->t_s, 11.0);
  EXPECT_EQ(back[4].fall_event_before_s, 1.5);
  const std::vector<SurvivalRow> again = survival_table(back);
  ASSERT_EQ(again.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(again[k].name, rows[k].name);
    EXPECT_EQ(again[k].survived, rows[k].survived);
    EXPECT_EQ(again[k].runs, rows[k].runs);
  }
}

}  // namespace
}  // namespace cmpc::scenario
