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

SwingPoint swing_reference(const Vec3& p0, const Vec3& p1, double height, double phase, double T) {
  SwingPoint out;
  phase = std::clamp(phase, 0.0, 1.0);
  T = std::max(T, 1e-3);
  double s, ds, dds;
  min_jerk(phase, s, ds, dds);
  for (int i = 0; i < 2; ++i) {
    out.p_world_m[i] = p0[i] + (p1[i] - p0[i]) * s;
    out.v_world_mps[i] = (p1[i] - p0[i]) * ds / T;
    out.a_world_mps2[i] = (p1[i] - p0[i]) * dds / (T * T);
  }
  const double apex = std::max(p0.z(), p1.z()) + height;
  const double half = 0.5 * T;
  const bool rising = phase < 0.5;
  const double u = rising ? phase * 2.0 : (phase - 0.5) * 2.0;
  const double z_from = rising ? p0.z() : apex, z_to = rising ? apex : p1.z();
  min_jerk(u, s, ds, dds);
  out.p_world_m.z() = z_from + (z_to - z_from) * s;
  out.v_world_mps.z() = (z_to - z_from) * ds / half;
  out.a_world_mps2.z() = (z_to - z_from) * dds / (half * half);
  return out;
}

}  // namespace cmpc
