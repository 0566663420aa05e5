#include "cmpc/control/envelope.hpp"

#include <algorithm>
#include <cmath>

#include "cmpc/math/units.hpp"

namespace cmpc {

namespace {

/// (v / limit)^2, or 0 with v forced to 0 when the limit is 0.
double share_squared(double& v, double limit) {
  if (limit <= 0.0) {
    v = 0.0;
    return 0.0;
  }
  const double r = v / limit;
  return r * r;
}

}  // namespace

OperatorCommand clamp_to_envelope(const GaitEnvelope& e, double speed_scale, const OperatorCommand& command) {
  OperatorCommand c = command;
  const double s = std::clamp(speed_scale, 0.0, 1.0);
  c.body_height_m = std::clamp(c.body_height_m, e.body_height_min_m, std::max(e.body_height_min_m, e.body_height_max_m));
  const double ax = s * (c.vx_mps >= 0.0 ? e.vx_max_mps : -e.vx_min_mps);
  const double n2 = share_squared(c.vx_mps, ax) + share_squared(c.vy_mps, s * e.vy_max_mps) +
                    share_squared(c.yaw_rate_radps, s * e.yaw_rate_max_dps * kDegToRad);
  if (n2 > 1.0) {
    const double k = 1.0 / std::sqrt(n2);
    c.vx_mps *= k;
    c.vy_mps *= k;
    c.yaw_rate_radps *= k;
  }
  return c;
}

}  // namespace cmpc
