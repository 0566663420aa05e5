#include "cmpc/scenario/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "cmpc/math/percentile.hpp"
#include "cmpc/math/rotation.hpp"
#include "cmpc/scenario/session.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/control/safety.hpp"
#include "cmpc/config/yaml_error.hpp"
#include "cmpc/scenario/command_schedule.hpp"
#include "cmpc/scenario/log_buffer.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/sim/simulation.hpp"
#include "cmpc/math/units.hpp"

namespace cmpc::scenario {

namespace {

constexpr double kRunOnAfterFall_s = 0.5;

/// Running sums of one expect window.
struct WindowSums {
  int samples = 0;
  double vx = 0, vy = 0, yaw_rate_dps = 0, z = 0, height = 0, roll_deg = 0, pitch_deg = 0;
  double max_abs_roll_deg = 0, max_abs_pitch_deg = 0;
  int airborne = 0;  ///< ticks with no foot on the ground
};

/// What the run measures on the true state, tick by tick (no allocation: the vectors are sized
/// before the run).
struct Accumulator {
  double max_abs_roll_deg = 0, max_abs_pitch_deg = 0;
  double peak_vx = 0, peak_vy = 0, peak_yaw_rate_dps = 0;
  std::vector<WindowSums> windows;
  std::vector<double> mpc_solve_us;
  std::vector<double> mpc_solve_t_s;
  int mpc_failures = 0;
  int mpc_qp_failures = 0, mpc_overruns = 0;
  SafetyCounters safety;
  double safe_mode_time_s = -1.0;  ///< -1: never
  double est_v_sq = 0, est_z_sq = 0, est_angle_sq = 0;
  int est_samples = 0;
  // x-y position drift: the estimate's error at the end minus at the start (after standing up),
  // over the true path length walked meanwhile
  Eigen::Vector2d est_xy_err_start = Eigen::Vector2d::Zero(), est_xy_err_last = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_true_xy = Eigen::Vector2d::Zero();
  double path_length_m = 0;
};

/// Heading-frame (yaw only) velocity of the trunk.
Vec3 heading_velocity(const BodyState& b) { return rot_z(b.rpy_rad.z()).transpose() * b.v_world_mps; }

void accumulate(const Scenario& sc, const TickSample& k, Accumulator& m) {
  const BodyState& truth = k.truth;
  const ControllerTelemetry& tel = k.telemetry;
  const double t = k.t_s;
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
    WindowSums& s = m.windows[i];
    ++s.samples;
    s.vx += vh.x();
    s.vy += vh.y();
    s.yaw_rate_dps += yaw_rate;
    s.z += truth.p_world_m.z();
    s.height += k.height_above_terrain_m;
    s.roll_deg += roll;
    s.pitch_deg += pitch;
    s.max_abs_roll_deg = std::max(s.max_abs_roll_deg, std::abs(roll));
    s.max_abs_pitch_deg = std::max(s.max_abs_pitch_deg, std::abs(pitch));
    if (std::none_of(k.foot_contacts.begin(), k.foot_contacts.end(), [](bool c) { return c; })) ++s.airborne;
  }
  if (tel.mpc_solved_this_tick) {
    if (m.mpc_solve_us.size() < m.mpc_solve_us.capacity()) {
      m.mpc_solve_us.push_back(tel.mpc_solve_us);
      m.mpc_solve_t_s.push_back(t);
    }
    if (tel.mpc_status != MpcStatus::kOk) ++m.mpc_failures;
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

/// The accumulated sums as metrics (means, RMS errors, percentiles).
void finish_metrics(const Scenario& sc, Accumulator& a, RunMetrics& m) {
  m.max_abs_roll_deg = a.max_abs_roll_deg;
  m.max_abs_pitch_deg = a.max_abs_pitch_deg;
  m.peak_vx_mps = a.peak_vx;
  m.peak_vy_mps = a.peak_vy;
  m.peak_yaw_rate_dps = a.peak_yaw_rate_dps;
  for (std::size_t i = 0; i < sc.expect.windows.size(); ++i) {
    const WindowSums& s = a.windows[i];
    const double n = std::max(1, s.samples);
    m.windows.push_back({sc.expect.windows[i].from_s, sc.expect.windows[i].to_s, s.samples, s.vx / n, s.vy / n,
                         s.yaw_rate_dps / n, s.z / n, s.height / n, s.roll_deg / n, s.pitch_deg / n,
                         s.max_abs_roll_deg, s.max_abs_pitch_deg, s.airborne / n});
  }
  MpcMetrics& mpc = m.mpc;
  mpc.solve_us = std::move(a.mpc_solve_us);
  mpc.solve_t_s = std::move(a.mpc_solve_t_s);
  if (!mpc.solve_us.empty()) {
    std::vector<double> sorted = mpc.solve_us;
    std::sort(sorted.begin(), sorted.end());
    mpc.solve_us_median = percentile_of_sorted(sorted, 0.5);
    mpc.solve_us_p99 = percentile_of_sorted(sorted, 0.99);
    mpc.solve_us_max = sorted.back();
  }
  mpc.failures = a.mpc_failures;
  mpc.qp_failures = a.mpc_qp_failures;
  mpc.overruns = a.mpc_overruns;
  if (a.safe_mode_time_s >= 0.0) m.safety.safe_mode_time_s = a.safe_mode_time_s;
  m.safety.counters = a.safety;
  EstimatorMetrics& e = m.estimator;
  e.kind = sc.estimator;
  e.samples = a.est_samples;
  if (a.est_samples > 0) {
    const double n = a.est_samples;
    e.velocity_rms_error_mps = std::sqrt(a.est_v_sq / n);
    e.height_rms_error_m = std::sqrt(a.est_z_sq / n);
    e.orientation_rms_error_deg = std::sqrt(a.est_angle_sq / n);
    e.distance_travelled_m = a.path_length_m;
    e.position_drift_m = (a.est_xy_err_last - a.est_xy_err_start).norm();
  }
  // per metre only when the robot went somewhere (a standing robot's drift is in metres)
  if (a.path_length_m >= 0.5) e.position_drift_per_m = (a.est_xy_err_last - a.est_xy_err_start).norm() / a.path_length_m;
}

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void check_max(std::vector<CheckResult>& out, const std::string& name, double value, const std::optional<double>& lim) {
  if (lim) out.push_back({name, value <= *lim, CheckResult::Kind::kNumber, value, "<= " + format_number(*lim)});
}

void check_min(std::vector<CheckResult>& out, const std::string& name, double value, const std::optional<double>& lim) {
  if (lim) out.push_back({name, value >= *lim, CheckResult::Kind::kNumber, value, ">= " + format_number(*lim)});
}

void check_range(std::vector<CheckResult>& out, const std::string& name, double value, const std::optional<Range>& r,
                 bool have_samples) {
  if (!r) return;
  const bool ok = have_samples && value >= (*r)[0] && value <= (*r)[1];
  out.push_back({name, ok, CheckResult::Kind::kNumber, have_samples ? std::optional<double>(value) : std::nullopt,
                 "in [" + format_number((*r)[0]) + ", " + format_number((*r)[1]) + "]" +
                     (have_samples ? "" : " (no samples in the window)")});
}

std::vector<CheckResult> evaluate(const Scenario& sc, const RunMetrics& m) {
  std::vector<CheckResult> out;
  const Expectations& e = sc.expect;
  // always checked: a fall is never a pass unless the scenario allows it (`no_fall: false`)
  out.push_back({"no_fall", !e.no_fall || !m.fell, CheckResult::Kind::kFlag, m.fell ? 0.0 : 1.0,
                 e.no_fall ? "true" : "any (no_fall: false)"});
  check_max(out, "max_abs_roll_deg", m.max_abs_roll_deg, e.max_abs_roll_deg);
  check_max(out, "max_abs_pitch_deg", m.max_abs_pitch_deg, e.max_abs_pitch_deg);
  for (std::size_t i = 0; i < e.windows.size(); ++i) {
    const WindowExpect& w = e.windows[i];
    const WindowMetrics& s = m.windows[i];
    const bool have = s.samples > 0;
    const std::string p = "windows[" + std::to_string(i) + "].";
    check_range(out, p + "vx_mps", s.vx_mps, w.vx_mps, have);
    check_range(out, p + "vy_mps", s.vy_mps, w.vy_mps, have);
    check_range(out, p + "yaw_rate_dps", s.yaw_rate_dps, w.yaw_rate_dps, have);
    check_range(out, p + "z_m", s.z_m, w.z_m, have);
    check_range(out, p + "height_m", s.height_m, w.height_m, have);
    check_range(out, p + "roll_deg", s.roll_deg, w.roll_deg, have);
    check_range(out, p + "pitch_deg", s.pitch_deg, w.pitch_deg, have);
    check_max(out, p + "max_abs_roll_deg", have ? s.max_abs_roll_deg : INFINITY, w.max_abs_roll_deg);
    check_max(out, p + "max_abs_pitch_deg", have ? s.max_abs_pitch_deg : INFINITY, w.max_abs_pitch_deg);
    check_range(out, p + "airborne_fraction", s.airborne_fraction, w.airborne_fraction, have);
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
    out.push_back({"max_mpc_failures", m.mpc.failures <= *e.max_mpc_failures, CheckResult::Kind::kCount,
                   static_cast<double>(m.mpc.failures), "<= " + std::to_string(*e.max_mpc_failures)});
  return out;
}

}  // namespace

RunResult run_scenario(const Scenario& sc_in, const RunOptions& opt) {
  Scenario sc_seeded = sc_in;
  sc_seeded.seed = opt.seed.value_or(sc_in.seed);
  SessionOptions so;
  so.stop_after_fall_s = kRunOnAfterFall_s;
  Session session(sc_seeded, so);
  const Scenario& sc = session.scenario();

  const long ticks = std::lround(sc.duration_s / sim::kTickPeriod_s);
  const long log_every = std::max(1L, std::lround(1.0 / (std::min(opt.log_hz, 1000.0) * sim::kTickPeriod_s)));
  RunResult r{RunMetrics{}, LogBuffer(opt.record_log ? static_cast<std::size_t>(ticks / log_every + 2) : 0,
                                      !opt.timing_in_log)};
  Accumulator acc;
  acc.windows.resize(sc.expect.windows.size());
  acc.mpc_solve_us.reserve(static_cast<std::size_t>(ticks + 1));
  acc.mpc_solve_t_s.reserve(static_cast<std::size_t>(ticks + 1));

  const auto wall_start = std::chrono::steady_clock::now();
  long tick = 0;
  StepStatus status = StepStatus::kOk;
  for (; tick < ticks; ++tick) {
    status = session.step_scheduled();
    const TickSample& k = session.last_tick();
    accumulate(sc, k, acc);
    if (tick % log_every == 0)
      r.log.append({k.t_s, &k.command, &k.truth, &k.telemetry, &k.q_rad, &k.dq_radps, &k.tau_Nm, k.foot_contacts,
                    k.terrain_z_m});
    if (status != StepStatus::kOk) break;
    if (opt.on_tick) opt.on_tick(session);
  }
  RunMetrics& m = r.metrics;
  m.scenario = sc.name;
  m.description = sc.description;
  m.seed = session.seed();
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  m.diverged = status == StepStatus::kDiverged;
  // a diverging step resets MuJoCo's state: report the last good tick's time
  m.sim_time_s = m.diverged ? session.last_tick().t_s : session.time_s();
  m.completed = !m.diverged && tick >= ticks;
  m.realtime_factor = m.wall_time_s > 0 ? m.sim_time_s / m.wall_time_s : 0.0;
  m.fell = session.fall().fell;
  m.fall_time_s = session.fall().time_s;
  m.fall_reason = std::string(session.fall().reason);
  m.final_state = session.true_state();
  finish_metrics(sc, acc, m);
  m.checks = evaluate(sc, m);
  m.passed = !m.diverged && (m.completed || m.fell) &&
             std::all_of(m.checks.begin(), m.checks.end(), [](const CheckResult& c) { return c.passed; });
  m.warnings = session.warnings();
  m.model_warnings = session.model_warnings();
  m.joint_torque_limit_Nm = session.robot().joint_torque_limit_Nm.maxCoeff();
  m.joint_velocity_limit_radps = session.robot().joint_velocity_limit_radps.maxCoeff();
  m.disturbances = sc.disturbances;
  return r;
}

}  // namespace cmpc::scenario
