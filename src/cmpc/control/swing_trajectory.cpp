#include "cmpc/control/swing_trajectory.hpp"

#include <algorithm>

namespace cmpc {

void min_jerk(double u, double& s, double& ds, double& dds) {
  u = std::clamp(u, 0.0, 1.0);
  const double u2 = u * u, u3 = u2 * u;
  s = u3 * (10.0 - 15.0 * u + 6.0 * u2);
  ds = 30.0 * u2 * (1.0 - u) * (1.0 - u);
  dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
}

namespace {

// Guards on the shape and timing the caller gives (not tuning: they keep the quintics defined).
constexpr double kMinWindowWidth = 1e-6;       // narrowest phase window of a blend
constexpr double kMinSwingDuration_s = 1e-3;   // shortest swing the reference is timed over
constexpr double kMinApexPhase = 0.05, kMaxApexPhase = 0.95;  // the rise and the descent both take time
constexpr double kMaxXyStartPhase = 0.9;       // the x-y blend starts by then ...
constexpr double kMinXyWindow = 0.1;           // ... and lasts at least this fraction of the swing

/// A quintic from 0 to 1 over the phase window [from, to] of a swing lasting T: s and its time
/// derivatives (zero outside the window).
void window_blend(double phase, double from, double to, double T, double& s, double& ds_dt, double& dds_dt2) {
  const double width_s = std::max(to - from, kMinWindowWidth) * T;
  double ds, dds;
  min_jerk((phase - from) / std::max(to - from, kMinWindowWidth), s, ds, dds);
  const bool inside = phase > from && phase < to;
  ds_dt = inside ? ds / width_s : 0.0;
  dds_dt2 = inside ? dds / (width_s * width_s) : 0.0;
}

}  // namespace

SwingPoint swing_reference(const Vec3& p0, const Vec3& p1, double height, double phase, double T,
                           const SwingShape& shape) {
  SwingPoint out;
  phase = std::clamp(phase, 0.0, 1.0);
  T = std::max(T, kMinSwingDuration_s);
  double apex_phase = std::clamp(shape.apex_phase, kMinApexPhase, kMaxApexPhase);
  double xy0 = std::clamp(shape.xy_start_phase, 0.0, kMaxXyStartPhase);
  double xy1 = std::clamp(shape.xy_end_phase, xy0 + kMinXyWindow, 1.0);
  // blend toward the plain arc (apex 0.5, x-y over the whole swing) where the shaped window
  // would need a mean x-y speed above the limit: window width w >= distance / (limit T)
  const double w_shape = xy1 - xy0;
  if (w_shape < 1.0 && shape.max_mean_xy_speed_mps > 0.0) {
    const double w_needed = (p1 - p0).head<2>().norm() / (shape.max_mean_xy_speed_mps * T);
    const double keep = std::clamp((1.0 - w_needed) / (1.0 - w_shape), 0.0, 1.0) *  // 1: the full shape
                        std::clamp(shape.weight, 0.0, 1.0);
    apex_phase = 0.5 + (apex_phase - 0.5) * keep;
    xy0 *= keep;
    xy1 = 1.0 - (1.0 - xy1) * keep;
  }
  double s, ds, dds;
  window_blend(phase, xy0, xy1, T, s, ds, dds);
  for (int i = 0; i < 2; ++i) {
    out.p_world_m[i] = p0[i] + (p1[i] - p0[i]) * s;
    out.v_world_mps[i] = (p1[i] - p0[i]) * ds;
    out.a_world_mps2[i] = (p1[i] - p0[i]) * dds;
  }
  const double apex = std::max(p0.z(), p1.z()) + height;
  const bool rising = phase < apex_phase;
  const double z_from = rising ? p0.z() : apex, z_to = rising ? apex : p1.z();
  if (rising)
    window_blend(phase, 0.0, apex_phase, T, s, ds, dds);
  else
    window_blend(phase, apex_phase, 1.0, T, s, ds, dds);
  out.p_world_m.z() = z_from + (z_to - z_from) * s;
  out.v_world_mps.z() = (z_to - z_from) * ds;
  out.a_world_mps2.z() = (z_to - z_from) * dds;
  return out;
}

}  // namespace cmpc
