#include "cmpc/scenario/log_buffer.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "cmpc/common/gait_id.hpp"
#include "cmpc/math/units.hpp"

namespace cmpc::scenario {

namespace {


/// How a column is printed: decimals after the point, or the gait name.
struct ColumnFormat {
  int decimals;
  bool gait = false;
};

std::vector<std::string> make_columns(std::vector<ColumnFormat>* formats) {
  std::vector<std::string> names;
  auto add = [&](const std::string& n, int decimals, bool gait = false) {
    names.push_back(n);
    if (formats) formats->push_back({decimals, gait});
  };
  add("t_s", 3);
  add("gait", 0, true);
  add("cmd_vx_mps", 4);
  add("cmd_vy_mps", 4);
  add("cmd_yaw_rate_dps", 3);
  add("cmd_body_height_m", 4);
  for (const std::string prefix : {"", "est_"}) {
    for (const char* n : {"x_m", "y_m", "z_m"}) add(prefix + n, 6);
    for (const char* n : {"roll_rad", "pitch_rad", "yaw_rad"}) add(prefix + n, 6);
    for (const char* n : {"vx_mps", "vy_mps", "vz_mps"}) add(prefix + n, 6);
    for (const char* n : {"wx_radps", "wy_radps", "wz_radps"}) add(prefix + n, 6);
  }
  for (const char* p : {"contact_", "touchdown_", "true_contact_"})
    for (int i = 0; i < kNumLegs; ++i) add(p + std::to_string(i), 0);
  for (int i = 0; i < kNumLegs; ++i)
    for (const char* a : {"fx_", "fy_", "fz_"}) add(a + std::to_string(i), 3);
  for (const char* p : {"q_", "dq_", "tau_"})
    for (int i = 0; i < kNumJoints; ++i) add(p + std::to_string(i), p[0] == 't' ? 3 : 6);
  add("mpc_solve_us", 1);
  add("mpc_status", 0);
  add("standing_up", 0);
  add("terrain_z_m", 4);
  add("mpc_mu", 3);
  add("guard_flags", 0);
  add("guard_gait", 0, true);
  add("guard_vx_mps", 4);
  add("guard_vy_mps", 4);
  add("guard_yaw_rate_dps", 3);
  add("capture_margin_m", 4);
  return names;
}

const std::vector<ColumnFormat>& formats() {
  static const std::vector<ColumnFormat> f = [] {
    std::vector<ColumnFormat> out;
    make_columns(&out);
    return out;
  }();
  return f;
}

void put_state(double*& v, const BodyState& b) {
  for (int k = 0; k < 3; ++k) *v++ = b.p_world_m[k];
  for (int k = 0; k < 3; ++k) *v++ = b.rpy_rad[k];
  for (int k = 0; k < 3; ++k) *v++ = b.v_world_mps[k];
  for (int k = 0; k < 3; ++k) *v++ = b.omega_world_radps[k];
}

}  // namespace

const std::vector<std::string>& LogBuffer::columns() {
  static const std::vector<std::string> names = make_columns(nullptr);
  return names;
}

LogBuffer::LogBuffer(std::size_t max_rows, bool deterministic)
    : max_rows_(max_rows), deterministic_(deterministic), values_(max_rows * columns().size(), 0.0) {}

void LogBuffer::append(const LogSample& s) {
  if (rows_ >= max_rows_) return;
  double* v = values_.data() + rows_ * columns().size();
  const ControllerTelemetry& t = *s.telemetry;
  *v++ = s.t_s;
  *v++ = static_cast<double>(static_cast<int>(t.gait));
  *v++ = s.command->vx_mps;
  *v++ = s.command->vy_mps;
  *v++ = s.command->yaw_rate_radps * kRadToDeg;
  *v++ = s.command->body_height_m;
  put_state(v, *s.truth);
  put_state(v, t.estimate);
  for (int i = 0; i < kNumLegs; ++i) *v++ = t.contact_scheduled[i];
  for (int i = 0; i < kNumLegs; ++i) *v++ = t.touchdown_detected[i];
  for (int i = 0; i < kNumLegs; ++i) *v++ = s.true_contact[i];
  for (int i = 0; i < kNumLegs; ++i)
    for (int k = 0; k < 3; ++k) *v++ = t.f_world_N[i][k];
  for (const Vec12* x : {s.q_rad, s.dq_radps, s.tau_Nm})
    for (int i = 0; i < kNumJoints; ++i) *v++ = (*x)[i];
  *v++ = deterministic_ ? 0.0 : t.mpc_solve_us;
  *v++ = static_cast<double>(static_cast<int>(t.mpc_status));
  *v++ = t.standing_up;
  *v++ = s.terrain_z_m;
  *v++ = t.friction_mu;
  *v++ = static_cast<double>(t.guard_flags);
  *v++ = static_cast<double>(static_cast<int>(t.guard_gait));
  *v++ = t.guard_vx_mps;
  *v++ = t.guard_vy_mps;
  *v++ = t.guard_yaw_rate_radps * kRadToDeg;
  *v++ = t.capture_margin_m;
  ++rows_;
}

void LogBuffer::write_csv(const std::string& path) const {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error("cannot write " + path);
  const std::vector<std::string>& names = columns();
  const std::vector<ColumnFormat>& fmt = formats();
  std::string line;
  for (std::size_t c = 0; c < names.size(); ++c) line += (c ? "," : "") + names[c];
  line += '\n';
  std::fputs(line.c_str(), f.get());
  char buf[64];
  for (std::size_t r = 0; r < rows_; ++r) {
    line.clear();
    const double* v = values_.data() + r * names.size();
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (c) line += ',';
      if (fmt[c].gait) {
        line += gait_name(static_cast<GaitId>(static_cast<int>(v[c])));
        continue;
      }
      const double x = v[c] == 0.0 ? 0.0 : v[c];  // no "-0"
      const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, fmt[c].decimals);
      const char* begin = buf;
      if (buf[0] == '-' && std::all_of(buf + 1, res.ptr, [](char ch) { return ch == '0' || ch == '.'; }))
        ++begin;  // "-0.000" -> "0.000"
      line.append(begin, static_cast<std::size_t>(res.ptr - begin));
    }
    line += '\n';
    std::fputs(line.c_str(), f.get());
  }
  if (std::ferror(f.get())) throw std::runtime_error("error writing " + path);
}

}  // namespace cmpc::scenario
