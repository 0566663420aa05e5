#include "cmpc/scenario/run_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "cmpc/control/safety.hpp"
#include "cmpc/math/units.hpp"

namespace cmpc::scenario {

namespace {


nlohmann::json optional_rounded(const std::optional<double>& x, double scale) {
  return x ? rounded(*x, scale) : nlohmann::json(nullptr);
}

nlohmann::json check_value(const CheckResult& c) {
  if (!c.value) return nullptr;
  switch (c.kind) {
    case CheckResult::Kind::kFlag: return *c.value != 0.0;
    case CheckResult::Kind::kCount: return static_cast<int>(*c.value);
    case CheckResult::Kind::kNumber: break;
  }
  return rounded(*c.value, 1e5);
}

void write_mpc_times(const std::string& path, const MpcMetrics& mpc) {
  std::ofstream out(path);
  if (!out) throw RunOutputError("cannot write " + path);
  out << "t_s,mpc_solve_us\n";
  char line[64];
  for (std::size_t i = 0; i < mpc.solve_us.size(); ++i) {
    std::snprintf(line, sizeof line, "%.3f,%.2f\n", mpc.solve_t_s[i], mpc.solve_us[i]);
    out << line;
  }
  out.close();
  if (!out) throw RunOutputError("error writing " + path);
}

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

nlohmann::json rounded(double x, double scale) {
  return std::isfinite(x) ? nlohmann::json(std::round(x * scale) / scale) : nlohmann::json(nullptr);
}

nlohmann::ordered_json summary_json(const RunMetrics& m) {
  nlohmann::ordered_json j;
  j["scenario"] = m.scenario;
  j["description"] = m.description;
  j["seed"] = m.seed;
  j["completed"] = m.completed;
  j["fell"] = m.fell;
  j["fall_time_s"] = m.fell ? nlohmann::json(rounded(m.fall_time_s, 1e3)) : nlohmann::json(nullptr);
  j["fall_reason"] = m.fell ? nlohmann::json(m.fall_reason) : nlohmann::json(nullptr);
  j["diverged"] = m.diverged;
  j["sim_time_s"] = rounded(m.sim_time_s, 1e3);
  j["wall_time_s"] = rounded(m.wall_time_s, 1e4);
  j["realtime_factor"] = rounded(m.realtime_factor, 10);
  j["max_abs_roll_deg"] = rounded(m.max_abs_roll_deg, 1e3);
  j["max_abs_pitch_deg"] = rounded(m.max_abs_pitch_deg, 1e3);
  const Vec3& p = m.final_state.p_world_m;
  j["final_position_m"] = {rounded(p.x()), rounded(p.y()), rounded(p.z())};
  j["final_yaw_deg"] = rounded(m.final_state.rpy_rad.z() * kRadToDeg, 1e2);
  j["peak"] = {{"vx_mps", rounded(m.peak_vx_mps, 1e3)},
               {"vy_mps", rounded(m.peak_vy_mps, 1e3)},
               {"yaw_rate_dps", rounded(m.peak_yaw_rate_dps, 1e2)}};
  j["windows"] = nlohmann::json::array();
  for (const WindowMetrics& w : m.windows) {
    auto mean = [&](double x, double scale) { return w.samples ? rounded(x, scale) : nlohmann::json(nullptr); };
    j["windows"].push_back({{"from_s", w.from_s}, {"to_s", w.to_s}, {"samples", w.samples},
                            {"vx_mps", mean(w.vx_mps, 1e3)}, {"vy_mps", mean(w.vy_mps, 1e3)},
                            {"yaw_rate_dps", mean(w.yaw_rate_dps, 1e2)}, {"z_m", mean(w.z_m, 1e4)},
                            {"height_m", mean(w.height_m, 1e4)}, {"roll_deg", mean(w.roll_deg, 1e3)},
                            {"pitch_deg", mean(w.pitch_deg, 1e3)},
                            {"max_abs_roll_deg", rounded(w.max_abs_roll_deg, 1e3)},
                            {"max_abs_pitch_deg", rounded(w.max_abs_pitch_deg, 1e3)},
                            {"airborne_fraction", mean(w.airborne_fraction, 1e3)}});
  }
  const MpcMetrics& mpc = m.mpc;
  const nlohmann::json solve_us = {{"median", optional_rounded(mpc.solve_us_median, 10)},
                                   {"p99", optional_rounded(mpc.solve_us_p99, 10)},
                                   {"max", optional_rounded(mpc.solve_us_max, 10)}};  // keys sorted
  j["mpc"] = {{"solves", mpc.solve_us.size()},
              {"solve_us", solve_us},
              {"failures", mpc.failures},
              {"qp_failures", mpc.qp_failures},
              {"overruns", mpc.overruns}};
  const SafetyCounters& sf = m.safety.counters;
  j["safety"] = {{"safe_mode", m.safety.safe_mode_time_s.has_value()},
                 {"safe_mode_time_s", optional_rounded(m.safety.safe_mode_time_s, 1e3)},
                 {"safe_mode_reason", safe_mode_reason_name(sf.safe_mode_reason)},
                 {"nonfinite_ticks", sf.nonfinite_ticks}, {"out_of_range_ticks", sf.out_of_range_ticks},
                 {"imu_lost_ticks", sf.imu_lost_ticks}, {"held_ticks", sf.held_ticks},
                 {"torque_nonfinite", sf.torque_nonfinite}, {"torque_clamped", sf.torque_clamped}};
  const EstimatorMetrics& e = m.estimator;
  j["estimator"] = {{"kind", std::string(estimator_name(e.kind))},
                    {"velocity_rms_error_mps", optional_rounded(e.velocity_rms_error_mps, 1e4)},
                    {"height_rms_error_m", optional_rounded(e.height_rms_error_m, 1e5)},
                    {"orientation_rms_error_deg", optional_rounded(e.orientation_rms_error_deg, 1e3)}};
  j["estimator"]["distance_travelled_m"] = optional_rounded(e.distance_travelled_m, 1e3);
  j["estimator"]["position_drift_m"] = optional_rounded(e.position_drift_m, 1e4);
  j["estimator"]["position_drift_per_m"] = optional_rounded(e.position_drift_per_m, 1e4);
  nlohmann::json checks = nlohmann::json::array();
  for (const CheckResult& c : m.checks)
    checks.push_back({{"name", c.name}, {"passed", c.passed}, {"value", check_value(c)}, {"expected", c.expected}});
  j["expect"] = {{"passed", m.passed}, {"checks", checks}};
  j["warnings"] = m.warnings;
  j["model_warnings"] = m.model_warnings;
  j["limits"] = {{"joint_torque_limit_Nm", m.joint_torque_limit_Nm},
                 {"joint_velocity_limit_radps", m.joint_velocity_limit_radps}};  // for the plots
  j["disturbances"] = nlohmann::json::array();  // the pushes, for the plots
  for (const Disturbance& d : m.disturbances)
    j["disturbances"].push_back({{"t_s", d.t_s}, {"duration_s", d.duration_s},
                                 {"force_N", {d.force_N.x(), d.force_N.y(), d.force_N.z()}},
                                 {"frame", d.force_in_body_frame ? "body" : "world"}});
  return j;
}

void write_run_outputs(const RunResult& run, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunOutputError("cannot create the output folder " + dir + ": " + ec.message());
  try {
    run.log.write_csv(dir + "/log.csv");
  } catch (const std::runtime_error& e) {
    throw RunOutputError(e.what());
  }
  write_mpc_times(dir + "/mpc_times.csv", run.metrics.mpc);
  const std::string summary = dir + "/summary.json";
  std::ofstream out(summary);
  if (!out) throw RunOutputError("cannot write " + summary);
  out << summary_json(run.metrics).dump(2) << "\n";
  out.close();
  if (!out) throw RunOutputError("error writing " + summary);
}

std::string format_human_summary(const RunMetrics& m, const std::string& dir) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << m.scenario << ": " << (m.passed ? "PASSED" : "FAILED") << "  (" << m.sim_time_s << " s simulated in "
    << m.wall_time_s << " s, " << std::setprecision(1) << m.realtime_factor << "x real time)\n";
  s.precision(2);
  const nlohmann::ordered_json j = summary_json(m);  // the figures as summary.json rounds them
  s << "  fell: " << (m.fell ? "yes at " + format_number(m.fall_time_s) + " s (" + m.fall_reason + ")" : "no")
    << (m.diverged ? "  DIVERGED" : "") << "   max |roll| " << j["max_abs_roll_deg"].get<double>() << " deg, max |pitch| "
    << j["max_abs_pitch_deg"].get<double>() << " deg\n";
  s << "  final position [" << j["final_position_m"][0].get<double>() << ", " << j["final_position_m"][1].get<double>()
    << ", " << j["final_position_m"][2].get<double>() << "] m, yaw " << j["final_yaw_deg"].get<double>() << " deg\n";
  if (m.safety.safe_mode_time_s)
    s << "  SAFE MODE latched at " << format_number(*m.safety.safe_mode_time_s) << " s ("
      << safe_mode_reason_name(m.safety.counters.safe_mode_reason) << "): damping only from then on\n";
  for (const CheckResult& c : m.checks) {
    s << "  " << (c.passed ? "ok    " : "FAILED") << " " << c.name << " = " << check_value(c).dump();
    if (c.kind == CheckResult::Kind::kFlag && m.fell) s << " (fell at " << format_number(m.fall_time_s) << " s)";
    s << " (expected " << c.expected << ")\n";
  }
  for (const std::string& w : m.model_warnings) s << "  warning: " << w << "\n";
  if (!m.warnings.empty()) s << "  MuJoCo warnings: " << m.warnings.size() << " (summary.json)\n";
  s << "  outputs: " << dir << "/log.csv, " << dir << "/summary.json, " << dir << "/mpc_times.csv\n";
  return s.str();
}

}  // namespace cmpc::scenario
