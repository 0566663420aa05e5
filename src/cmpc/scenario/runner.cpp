#include "cmpc/scenario/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "cmpc/config/robot_file.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/control/safety.hpp"
#include "cmpc/math/rotation.hpp"
#include "cmpc/config/yaml_error.hpp"
#include "cmpc/scenario/command_schedule.hpp"
#include "cmpc/scenario/log_buffer.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/sim/simulation.hpp"

namespace cmpc::scenario {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr double kFallHeightFraction = 0.4;
constexpr double kFallAngle_deg = 60.0;
constexpr double kRunOnAfterFall_s = 0.5;

/// Running statistics of one expect window.
struct WindowStats {
  int samples = 0;
  double vx = 0, vy = 0, yaw_rate_dps = 0, z = 0, height = 0, roll_deg = 0, pitch_deg = 0;
  double max_abs_roll_deg = 0, max_abs_pitch_deg = 0;
};

/// What the run measures on the true state, tick by tick.
struct Metrics {
  double max_abs_roll_deg = 0, max_abs_pitch_deg = 0;
  double peak_vx = 0, peak_vy = 0, peak_yaw_rate_dps = 0;
  std::vector<WindowStats> windows;
  std::vector<double> mpc_solve_us;
  std::vector<double> mpc_solve_t_s;  ///< when each update ran (sim time)
  int mpc_failures = 0;
  int mpc_qp_failures = 0, mpc_overruns = 0;  ///< the controller's counters (telemetry)
  SafetyCounters safety;                      ///< the safety guard's counters (telemetry)
  double safe_mode_time_s = -1.0;             ///< when the safe damping mode began (-1: never)
  double est_v_sq = 0, est_z_sq = 0, est_angle_sq = 0;
  int est_samples = 0;
  // x-y position drift: the estimate's error at the end minus at the start (after standing up),
  // over the true path length walked meanwhile
  Eigen::Vector2d est_xy_err_start = Eigen::Vector2d::Zero(), est_xy_err_last = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_true_xy = Eigen::Vector2d::Zero();
  double path_length_m = 0;
  BodyState final_state;
};

/// Heading-frame (yaw only) velocity of the trunk.
Vec3 heading_velocity(const BodyState& b) { return rot_z(b.rpy_rad.z()).transpose() * b.v_world_mps; }

void accumulate(const Scenario& sc, double t, const BodyState& truth, double height, const ControllerTelemetry& tel,
                Metrics& m) {
  const double roll = truth.rpy_rad.x() * kRadToDeg, pitch = truth.rpy_rad.y() * kRadToDeg;
  const double yaw_rate = truth.omega_world_radps.z() * kRadToDeg;
  const Vec3 vh = heading_velocity(truth);
  m.max_abs_roll_deg = std::max(m.max_abs_roll_deg, std::abs(roll));
  m.max_abs_pitch_deg = std::max(m.max_abs_pitch_deg, std::abs(pitch));
  m.peak_vx = std::max(m.peak_vx, std::abs(vh.x()));
  m.peak_vy = std::max(m.peak_vy, std::abs(vh.y()));
  m.peak_yaw_rate_dps = std::max(m.peak_yaw_rate_dps, std::abs(yaw_rate));
  for (std::size_t i = 0; i < sc.expect.windows.size(); ++i) {
    const WindowExpect& w = sc.expect.windows[i];
    if (t < w.from_s || t > w.to_s) continue;
    WindowStats& s = m.windows[i];
    ++s.samples;
    s.vx += vh.x();
    s.vy += vh.y();
    s.yaw_rate_dps += yaw_rate;
    s.z += truth.p_world_m.z();
    s.height += height;
    s.roll_deg += roll;
    s.pitch_deg += pitch;
    s.max_abs_roll_deg = std::max(s.max_abs_roll_deg, std::abs(roll));
    s.max_abs_pitch_deg = std::max(s.max_abs_pitch_deg, std::abs(pitch));
  }
  if (tel.mpc_solved_this_tick) {
    if (m.mpc_solve_us.size() < m.mpc_solve_us.capacity()) {
      m.mpc_solve_us.push_back(tel.mpc_solve_us);
      m.mpc_solve_t_s.push_back(t);
    }
    if (tel.mpc_status != 0) ++m.mpc_failures;
  }
  m.mpc_qp_failures = tel.mpc_qp_failures;
  m.mpc_overruns = tel.mpc_overruns;
  m.safety = tel.safety;
  if (tel.safe_mode && m.safe_mode_time_s < 0.0) m.safe_mode_time_s = t;
  if (!tel.standing_up) {
    const BodyState& e = tel.estimate;
    m.est_v_sq += (e.v_world_mps - truth.v_world_mps).squaredNorm();
    m.est_z_sq += std::pow(e.p_world_m.z() - truth.p_world_m.z(), 2);
    const Eigen::AngleAxisd err(e.R_body_to_world.transpose() * truth.R_body_to_world);
    m.est_angle_sq += std::pow(err.angle() * kRadToDeg, 2);
    const Eigen::Vector2d xy_err = (e.p_world_m - truth.p_world_m).head<2>();
    if (m.est_samples == 0) m.est_xy_err_start = xy_err;
    else m.path_length_m += (truth.p_world_m.head<2>() - m.last_true_xy).norm();
    m.last_true_xy = truth.p_world_m.head<2>();
    m.est_xy_err_last = xy_err;
    ++m.est_samples;
  }
}

/// The fall condition of DESIGN.md; the reason, or "" when standing.

nlohmann::json rounded(double x, double scale = 1e4) {
  return std::isfinite(x) ? nlohmann::json(std::round(x * scale) / scale) : nlohmann::json(nullptr);
}

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void check_max(std::vector<CheckResult>& out, const std::string& name, double value, const std::optional<double>& lim) {
  if (lim) out.push_back({name, value <= *lim, rounded(value, 1e5), "<= " + format_number(*lim)});
}

void check_min(std::vector<CheckResult>& out, const std::string& name, double value, const std::optional<double>& lim) {
  if (lim) out.push_back({name, value >= *lim, rounded(value, 1e5), ">= " + format_number(*lim)});
}

void check_range(std::vector<CheckResult>& out, const std::string& name, double value, const std::optional<Range>& r,
                 bool have_samples) {
  if (!r) return;
  const bool ok = have_samples && value >= (*r)[0] && value <= (*r)[1];
  out.push_back({name, ok, have_samples ? rounded(value, 1e5) : nlohmann::json(nullptr),
                 "in [" + format_number((*r)[0]) + ", " + format_number((*r)[1]) + "]" +
                     (have_samples ? "" : " (no samples in the window)")});
}

std::vector<CheckResult> evaluate(const Scenario& sc, const Metrics& m, const RunResult& r) {
  std::vector<CheckResult> out;
  const Expectations& e = sc.expect;
  if (e.no_fall) out.push_back({"no_fall", !*e.no_fall || !r.fell, r.fell, *e.no_fall ? "false" : "any"});
  check_max(out, "max_abs_roll_deg", m.max_abs_roll_deg, e.max_abs_roll_deg);
  check_max(out, "max_abs_pitch_deg", m.max_abs_pitch_deg, e.max_abs_pitch_deg);
  for (std::size_t i = 0; i < e.windows.size(); ++i) {
    const WindowExpect& w = e.windows[i];
    const WindowStats& s = m.windows[i];
    const bool have = s.samples > 0;
    const double n = std::max(1, s.samples);
    const std::string p = "windows[" + std::to_string(i) + "].";
    check_range(out, p + "vx_mps", s.vx / n, w.vx_mps, have);
    check_range(out, p + "vy_mps", s.vy / n, w.vy_mps, have);
    check_range(out, p + "yaw_rate_dps", s.yaw_rate_dps / n, w.yaw_rate_dps, have);
    check_range(out, p + "z_m", s.z / n, w.z_m, have);
    check_range(out, p + "height_m", s.height / n, w.height_m, have);
    check_range(out, p + "roll_deg", s.roll_deg / n, w.roll_deg, have);
    check_range(out, p + "pitch_deg", s.pitch_deg / n, w.pitch_deg, have);
    check_max(out, p + "max_abs_roll_deg", have ? s.max_abs_roll_deg : INFINITY, w.max_abs_roll_deg);
    check_max(out, p + "max_abs_pitch_deg", have ? s.max_abs_pitch_deg : INFINITY, w.max_abs_pitch_deg);
  }
  const Vec3& p = m.final_state.p_world_m;
  check_min(out, "min_x_m", p.x(), e.min_x_m);
  check_max(out, "max_x_m", p.x(), e.max_x_m);
  check_min(out, "min_y_m", p.y(), e.min_y_m);
  check_max(out, "max_y_m", p.y(), e.max_y_m);
  check_min(out, "min_z_m", p.z(), e.min_z_m);
  check_max(out, "max_z_m", p.z(), e.max_z_m);
  check_range(out, "final_yaw_deg", m.final_state.rpy_rad.z() * kRadToDeg, e.final_yaw_deg, true);
  if (e.max_mpc_failures)
    out.push_back({"max_mpc_failures", m.mpc_failures <= *e.max_mpc_failures, m.mpc_failures,
                   "<= " + std::to_string(*e.max_mpc_failures)});
  return out;
}

/// The wall-clock time of every MPC update (build + solve), apart from log.csv so that the log
/// stays byte-identical from run to run.
void write_mpc_times(const std::string& path, const Metrics& m) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "t_s,mpc_solve_us\n";
  char line[64];
  for (std::size_t i = 0; i < m.mpc_solve_us.size(); ++i) {
    std::snprintf(line, sizeof line, "%.3f,%.2f\n", m.mpc_solve_t_s[i], m.mpc_solve_us[i]);
    out << line;
  }
}

nlohmann::json percentile_stats(std::vector<double> v) {
  if (v.empty()) return {{"median", nullptr}, {"p99", nullptr}, {"max", nullptr}};
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))]; };
  return {{"median", rounded(at(0.5), 10)}, {"p99", rounded(at(0.99), 10)}, {"max", rounded(v.back(), 10)}};
}

nlohmann::ordered_json summary_json(const Scenario& sc, const Metrics& m, const RunResult& r, std::uint64_t seed,
                            const std::vector<std::string>& warnings) {
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["description"] = sc.description;
  j["seed"] = seed;
  j["completed"] = r.completed;
  j["fell"] = r.fell;
  j["fall_time_s"] = r.fell ? nlohmann::json(rounded(r.fall_time_s, 1e3)) : nlohmann::json(nullptr);
  j["fall_reason"] = r.fell ? nlohmann::json(r.fall_reason) : nlohmann::json(nullptr);
  j["diverged"] = r.diverged;
  j["sim_time_s"] = rounded(r.sim_time_s, 1e3);
  j["wall_time_s"] = rounded(r.wall_time_s, 1e4);
  j["realtime_factor"] = rounded(r.realtime_factor, 10);
  j["max_abs_roll_deg"] = rounded(m.max_abs_roll_deg, 1e3);
  j["max_abs_pitch_deg"] = rounded(m.max_abs_pitch_deg, 1e3);
  const Vec3& p = m.final_state.p_world_m;
  j["final_position_m"] = {rounded(p.x()), rounded(p.y()), rounded(p.z())};
  j["final_yaw_deg"] = rounded(m.final_state.rpy_rad.z() * kRadToDeg, 1e2);
  j["peak"] = {{"vx_mps", rounded(m.peak_vx, 1e3)},
               {"vy_mps", rounded(m.peak_vy, 1e3)},
               {"yaw_rate_dps", rounded(m.peak_yaw_rate_dps, 1e2)}};
  j["windows"] = nlohmann::json::array();
  for (std::size_t i = 0; i < sc.expect.windows.size(); ++i) {
    const WindowStats& s = m.windows[i];
    const double n = std::max(1, s.samples);
    auto mean = [&](double sum, double scale) { return s.samples ? rounded(sum / n, scale) : nlohmann::json(nullptr); };
    j["windows"].push_back({{"from_s", sc.expect.windows[i].from_s}, {"to_s", sc.expect.windows[i].to_s},
                            {"samples", s.samples}, {"vx_mps", mean(s.vx, 1e3)}, {"vy_mps", mean(s.vy, 1e3)},
                            {"yaw_rate_dps", mean(s.yaw_rate_dps, 1e2)}, {"z_m", mean(s.z, 1e4)},
                            {"height_m", mean(s.height, 1e4)}, {"roll_deg", mean(s.roll_deg, 1e3)},
                            {"pitch_deg", mean(s.pitch_deg, 1e3)},
                            {"max_abs_roll_deg", rounded(s.max_abs_roll_deg, 1e3)},
                            {"max_abs_pitch_deg", rounded(s.max_abs_pitch_deg, 1e3)}});
  }
  j["mpc"] = {{"solves", m.mpc_solve_us.size()}, {"solve_us", percentile_stats(m.mpc_solve_us)},
              {"failures", m.mpc_failures}, {"qp_failures", m.mpc_qp_failures}, {"overruns", m.mpc_overruns}};
  const SafetyCounters& sf = m.safety;
  j["safety"] = {{"safe_mode", m.safe_mode_time_s >= 0.0},
                 {"safe_mode_time_s", m.safe_mode_time_s >= 0.0 ? rounded(m.safe_mode_time_s, 1e3) : nlohmann::json(nullptr)},
                 {"safe_mode_reason", safe_mode_reason_name(sf.safe_mode_reason)},
                 {"nonfinite_ticks", sf.nonfinite_ticks}, {"out_of_range_ticks", sf.out_of_range_ticks},
                 {"imu_lost_ticks", sf.imu_lost_ticks}, {"held_ticks", sf.held_ticks},
                 {"torque_nonfinite", sf.torque_nonfinite}, {"torque_clamped", sf.torque_clamped}};
  const double ne = m.est_samples;
  auto rms = [&](double sq, double scale) { return ne > 0 ? rounded(std::sqrt(sq / ne), scale) : nlohmann::json(nullptr); };
  j["estimator"] = {{"kind", std::string(estimator_name(sc.estimator))},
                    {"velocity_rms_error_mps", rms(m.est_v_sq, 1e4)},
                    {"height_rms_error_m", rms(m.est_z_sq, 1e5)},
                    {"orientation_rms_error_deg", rms(m.est_angle_sq, 1e3)}};
  const double drift = (m.est_xy_err_last - m.est_xy_err_start).norm();
  j["estimator"]["distance_travelled_m"] = ne > 0 ? rounded(m.path_length_m, 1e3) : nlohmann::json(nullptr);
  j["estimator"]["position_drift_m"] = ne > 0 ? rounded(drift, 1e4) : nlohmann::json(nullptr);
  // per metre only when the robot went somewhere (a standing robot's drift is in metres)
  j["estimator"]["position_drift_per_m"] = m.path_length_m >= 0.5 ? rounded(drift / m.path_length_m, 1e4) : nlohmann::json(nullptr);
  nlohmann::json checks = nlohmann::json::array();
  for (const CheckResult& c : r.checks)
    checks.push_back({{"name", c.name}, {"passed", c.passed}, {"value", c.value}, {"expected", c.expected}});
  j["expect"] = {{"passed", r.passed}, {"checks", checks}};
  j["warnings"] = warnings;
  return j;
}

/// Total push force and application point at time t (world-frame force).
void active_push(const Scenario& sc, double t, const Mat3& R, Vec3& force_world, Vec3& point_body) {
  force_world.setZero();
  point_body.setZero();
  for (const Disturbance& d : sc.disturbances) {
    if (t < d.t_s || t >= d.t_s + d.duration_s) continue;
    force_world += d.force_in_body_frame ? Vec3(R * d.force_N) : d.force_N;
    point_body = d.point_body_m;
  }
}

OperatorCommand initial_command(const RobotModel& robot) {
  OperatorCommand c;
  c.body_height_m = robot.nominal_body_height_m;
  return c;
}

}  // namespace

std::string fall_reason(const BodyState& b, double height_above_terrain, bool trunk_contact, double nominal_height) {
  if (height_above_terrain < kFallHeightFraction * nominal_height) return "trunk too low";
  if (std::abs(b.rpy_rad.x()) * kRadToDeg > kFallAngle_deg) return "roll over 60 deg";
  if (std::abs(b.rpy_rad.y()) * kRadToDeg > kFallAngle_deg) return "pitch over 60 deg";
  if (trunk_contact) return "trunk touched the terrain";
  return "";
}

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  const std::uint64_t seed = opt.seed.value_or(sc.seed);
  const RobotModel nominal = load_robot_model(sc.robot_path);
  const RobotOverrides& ro = sc.robot_overrides;
  const RobotModel robot = sim::with_actuator_limits(nominal, ro.torque_limit_Nm.value_or(nominal.joint_torque_limit_Nm),
                                                     ro.joint_velocity_limit_radps.value_or(nominal.joint_velocity_limit_radps));
  sim::SimulationOptions so;
  so.terrain = sc.terrain;
  so.initial_lying = sc.initial_lying;
  so.payload_kg = ro.payload_kg;
  so.payload_offset_body_m = ro.payload_offset_body_m;
  so.sensor_noise_scale = ro.sensor_noise_scale;
  so.seed = seed;
  sim::Simulation sim(robot, so);

  ControllerSetup setup;
  setup.robot = &robot;
  setup.config_dir = repo_root() + "/config";
  setup.overrides = sc.controller_overrides;
  setup.estimator = sc.estimator;
  setup.tick_period_s = sim::kTickPeriod_s;
  setup.starts_lying = sc.initial_lying;
  std::unique_ptr<Controller> controller;
  try {
    controller = make_controller(setup);
  } catch (const ControllerConfigError& e) {
    throw YamlError(sc.file, "controller_overrides." + e.key(), e.what());
  }

  const CommandSchedule schedule(sc.commands, initial_command(robot));
  const long ticks = std::lround(sc.duration_s / sim::kTickPeriod_s);
  const long log_every = std::max(1L, std::lround(1.0 / (std::min(opt.log_hz, 1000.0) * sim::kTickPeriod_s)));
  LogBuffer log(static_cast<std::size_t>(ticks / log_every + 2), !opt.timing_in_log);
  Metrics m;
  m.windows.resize(sc.expect.windows.size());
  m.mpc_solve_us.reserve(static_cast<std::size_t>(ticks + 1));
  m.mpc_solve_t_s.reserve(static_cast<std::size_t>(ticks + 1));

  RunResult r;
  SensorReadings sensors;
  BodyState truth;
  JointTorques torques;
  ControllerTelemetry telemetry;
  bool armed = !sc.initial_lying;
  const auto wall_start = std::chrono::steady_clock::now();
  long tick = 0;
  double last_good_t_s = 0.0;  // a diverging step resets MuJoCo's state: report the last good one
  for (; tick < ticks; ++tick) {
    const double t = sim.time_s();
    last_good_t_s = t;
    sim.read_sensors(sensors);
    sim.true_state(truth);
    const OperatorCommand command = schedule.at(t);
    controller->tick(sensors, sc.estimator == EstimatorChoice::kGroundTruth ? &truth : nullptr, command, torques,
                     telemetry);
    const Vec12& tau = sim.set_torques(torques.tau_Nm);
    Vec3 push_world, push_point;
    active_push(sc, t, truth.R_body_to_world, push_world, push_point);
    sim.set_push(push_world, push_point);

    const double terrain_z = sim.terrain().height(truth.p_world_m.x(), truth.p_world_m.y());
    const double height = truth.p_world_m.z() - terrain_z;
    accumulate(sc, t, truth, height, telemetry, m);
    if (tick % log_every == 0) {
      const Vec12 q = sim.true_q_rad(), dq = sim.true_dq_radps();
      log.append({t, &command, &truth, &telemetry, &q, &dq, &tau, sim.foot_contacts(), terrain_z});
    }
    armed = armed || !telemetry.standing_up;
    if (armed && !r.fell) {
      const std::string why = fall_reason(truth, height, sim.trunk_touches_terrain(), robot.nominal_body_height_m);
      if (!why.empty()) {
        r.fell = true;
        r.fall_time_s = t;
        r.fall_reason = why;
      }
    }
    if (r.fell && t >= r.fall_time_s + kRunOnAfterFall_s) break;
    if (opt.on_tick) opt.on_tick(sim, {t, &command, &truth, &telemetry});
    if (sim.tick() == sim::TickStatus::kDiverged) {
      r.diverged = true;
      break;
    }
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.sim_time_s = r.diverged ? last_good_t_s : sim.time_s();
  r.completed = !r.diverged && tick >= ticks;
  r.realtime_factor = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  if (r.diverged)
    m.final_state = truth;  // read before the step that diverged
  else
    sim.true_state(m.final_state);
  r.checks = evaluate(sc, m, r);
  r.passed = !r.diverged && (r.completed || r.fell) &&
             std::all_of(r.checks.begin(), r.checks.end(), [](const CheckResult& c) { return c.passed; });
  r.summary = summary_json(sc, m, r, seed, sim.warnings());
  r.summary["limits"] = {{"joint_torque_Nm", robot.joint_torque_limit_Nm},
                         {"joint_velocity_radps", robot.joint_velocity_limit_radps}};  // for the plots

  r.out_dir = opt.out_dir.empty() ? "out/" + sc.name : opt.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(r.out_dir, ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + r.out_dir + ": " + ec.message());
  log.write_csv(r.out_dir + "/log.csv");
  write_mpc_times(r.out_dir + "/mpc_times.csv", m);
  std::ofstream(r.out_dir + "/summary.json") << r.summary.dump(2) << "\n";
  return r;
}

std::string format_human_summary(const Scenario& sc, const RunResult& r) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << sc.name << ": " << (r.passed ? "PASSED" : "FAILED") << "  (" << r.sim_time_s << " s simulated in "
    << r.wall_time_s << " s, " << std::setprecision(1) << r.realtime_factor << "x real time)\n";
  s.precision(2);
  const auto& j = r.summary;
  s << "  fell: " << (r.fell ? "yes at " + format_number(r.fall_time_s) + " s (" + r.fall_reason + ")" : "no")
    << (r.diverged ? "  DIVERGED" : "") << "   max |roll| " << j["max_abs_roll_deg"].get<double>() << " deg, max |pitch| "
    << j["max_abs_pitch_deg"].get<double>() << " deg\n";
  s << "  final position [" << j["final_position_m"][0].get<double>() << ", " << j["final_position_m"][1].get<double>()
    << ", " << j["final_position_m"][2].get<double>() << "] m, yaw " << j["final_yaw_deg"].get<double>() << " deg\n";
  for (const CheckResult& c : r.checks)
    s << "  " << (c.passed ? "ok    " : "FAILED") << " " << c.name << " = " << c.value.dump() << " (expected "
      << c.expected << ")\n";
  if (!r.summary["warnings"].empty()) s << "  MuJoCo warnings: " << r.summary["warnings"].size() << " (summary.json)\n";
  s << "  outputs: " << r.out_dir << "/log.csv, " << r.out_dir << "/summary.json, " << r.out_dir << "/mpc_times.csv\n";
  return s.str();
}

}  // namespace cmpc::scenario
