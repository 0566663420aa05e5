#include "cmpc/estimate/friction_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "cmpc/math/rotation.hpp"

namespace cmpc {

FrictionEstimate initial_friction_estimate(const FrictionEstimateParams& params, double mu_nominal) {
  FrictionEstimate est;
  est.mu = std::max(params.min_mu, mu_nominal);
  return est;
}

bool contact_point_sliding(const FrictionEstimateParams& params, const Vec3& v) {
  const double speed = v.head<2>().norm();
  return std::abs(v.z()) < params.slip_speed_mps && speed > params.slip_speed_mps;  // false for NaN
}

bool update_friction_estimate(const FrictionEstimateParams& params, double mu_nominal, double weight_N,
                              const std::array<FrictionFoot, kNumLegs>& feet, double dt_s, FrictionEstimate& est,
                              const Vec3& normal) {
  const double nominal = std::max(params.min_mu, mu_nominal);
  if (!params.enabled || !(dt_s > 0.0)) {
    if (!params.enabled) est.mu = nominal;
    return false;
  }
  // the force in the ground's frame (t1, t2, n) of the MPC's pyramid; level: the world's
  const bool level = normal.x() == 0.0 && normal.y() == 0.0;
  const Mat3 frame = level ? Mat3::Identity() : ground_frame(normal);
  bool lowered = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const FrictionFoot& f = feet[leg];
    const Vec3 force = level ? f.f_cmd_world_N : Vec3(frame * f.f_cmd_world_N);
    const double fz = force.z();
    const bool pushing = f.contact && f.time_in_contact_s >= params.settle_s &&
                         f.stance_time_left_s >= params.settle_s && fz >= params.min_load_fraction * weight_N;
    const bool sliding = pushing && f.sliding;
    const double before_s = est.sliding_s[leg];
    est.sliding_s[leg] = sliding ? before_s + dt_s : 0.0;
    // one slip per episode of sliding: when it has lasted slip_time_s
    const double threshold_s = params.slip_time_s - 1e-9;
    if (!(before_s < threshold_s && est.sliding_s[leg] >= threshold_s)) continue;
    // the pyramid's bound in the direction the foot pushed is mu / max(|cos|, |sin|) of that
    // direction: the new mu puts it at margin x the ratio that slipped
    const Eigen::Vector2d f_xy = force.head<2>();
    const double f_t = f_xy.norm();
    if (!(f_t > 0.0) || !std::isfinite(f_t)) continue;
    const double bound = params.margin * f_xy.cwiseAbs().maxCoeff() / fz;
    if (!(bound >= params.min_mu)) continue;  // not the friction: a foot off an edge, or not loaded
    ++est.slips;
    // one slip moves the estimate at most max_step of the way (a single misjudged slip costs little)
    const double lowest = (1.0 - params.max_step) * est.mu;
    if (bound < est.mu) {
      est.mu = std::max({bound, lowest, params.min_mu});
      lowered = true;
    }
  }
  if (!lowered) est.mu = std::min(nominal, est.mu + params.recovery_per_s * dt_s);
  return lowered;
}

}  // namespace cmpc
