#include "cmpc/estimate/kalman_filter.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace cmpc {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using KfGain = Eigen::Matrix<double, kKfStates, 6>;

/// 1 - trust per axis, trust clamped to [0, 1] (a non-finite trust counts as 0).
Vec3 distrust(const Vec3& trust) {
  Vec3 d;
  for (int k = 0; k < 3; ++k) d[k] = std::isfinite(trust[k]) ? 1.0 - std::clamp(trust[k], 0.0, 1.0) : 1.0;
  return d;
}

}  // namespace

void PositionVelocityFilter::initialise(const Vec3& p, const Vec3& v, const std::array<Vec3, kNumLegs>& rel) {
  x_.setZero();
  x_.segment<3>(kKfPos) = p;
  x_.segment<3>(kKfVel) = v;
  for (int leg = 0; leg < kNumLegs; ++leg) x_.segment<3>(kf_foot(leg)) = p + rel[leg];
  P_.setZero();
  const double sp2 = params_.initial_position_sigma_m * params_.initial_position_sigma_m;
  const double sv2 = params_.initial_velocity_sigma_mps * params_.initial_velocity_sigma_mps;
  P_.diagonal().setConstant(sp2);
  P_.diagonal().segment<3>(kKfVel).setConstant(sv2);
  initialised_ = true;
}

void PositionVelocityFilter::predict(const Vec3& a_world, bool a_valid, const std::array<LegMeasurement, kNumLegs>& legs,
                                     double dt) {
  last_dt_s_ = dt;
  const bool use_a = a_valid && a_world.allFinite();
  const Vec3 a = use_a ? a_world : Vec3::Zero();
  // x <- F x + B u
  x_.segment<3>(kKfPos) += x_.segment<3>(kKfVel) * dt + 0.5 * a * dt * dt;
  x_.segment<3>(kKfVel) += a * dt;
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (legs[leg].u_roll_world_mps.allFinite()) x_.segment<3>(kf_foot(leg)) += legs[leg].u_roll_world_mps * dt;
  // P <- F P F^T + Q, F = I + dt (p <- v): rows then columns
  P_.middleRows<3>(kKfPos) += dt * P_.middleRows<3>(kKfVel);
  P_.middleCols<3>(kKfPos) += dt * P_.middleCols<3>(kKfVel);
  const KalmanFilterParams& k = params_;
  double qa = k.accel_noise_mps2_per_sqrt_hz * k.accel_noise_mps2_per_sqrt_hz * dt;
  if (!use_a) qa += std::pow(k.dropped_input_accel_sigma_mps2 * dt, 2);
  P_.diagonal().segment<3>(kKfPos).array() += k.position_noise_m_per_sqrt_hz * k.position_noise_m_per_sqrt_hz * dt;
  P_.diagonal().segment<3>(kKfVel).array() += qa;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 qf = (k.foot_noise_m_per_sqrt_hz * k.foot_noise_m_per_sqrt_hz +
                     distrust(legs[leg].trust).array() * k.untrusted_foot_noise_m_per_sqrt_hz *
                         k.untrusted_foot_noise_m_per_sqrt_hz) * dt;
    P_.diagonal().segment<3>(kf_foot(leg)) += qf;
  }
}

bool PositionVelocityFilter::update_leg(int leg, const LegMeasurement& m) {
  if (!initialised_ || leg < 0 || leg >= kNumLegs) return false;
  if (!m.p_foot_rel_world_m.allFinite() || !m.v_trunk_world_mps.allFinite()) return false;
  const int f = kf_foot(leg);
  // innovation y = z - H x, H = [[-I (p), I (foot)], [I (v)]]
  Vec6 y;
  y.head<3>() = m.p_foot_rel_world_m - (x_.segment<3>(f) - x_.segment<3>(kKfPos));
  y.tail<3>() = m.v_trunk_world_mps - x_.segment<3>(kKfVel);
  // P H^T (18 x 6) and S = H P H^T + R (6 x 6), using H's structure
  KfGain PHt;
  PHt.leftCols<3>() = P_.middleCols<3>(f) - P_.middleCols<3>(kKfPos);
  PHt.rightCols<3>() = P_.middleCols<3>(kKfVel);
  Mat6 S;
  S.topRows<3>() = PHt.middleRows<3>(f) - PHt.middleRows<3>(kKfPos);
  S.bottomRows<3>() = PHt.middleRows<3>(kKfVel);
  const KalmanFilterParams& k = params_;
  Vec3 untrusted = distrust(m.trust);
  if (m.slipping) {
    // this tick the foot is free and its leg says nothing about the trunk
    untrusted.setOnes();
    P_.diagonal().segment<3>(f).array() += k.untrusted_foot_noise_m_per_sqrt_hz * k.untrusted_foot_noise_m_per_sqrt_hz * last_dt_s_;
    PHt.leftCols<3>() = P_.middleCols<3>(f) - P_.middleCols<3>(kKfPos);
    S.topRows<3>() = PHt.middleRows<3>(f) - PHt.middleRows<3>(kKfPos);
    S.bottomRows<3>() = PHt.middleRows<3>(kKfVel);
  }
  const Vec3 inflation = (1.0 + untrusted.array() * k.untrusted_variance_scale).matrix();
  S.diagonal().head<3>() += k.kinematic_position_noise_m * k.kinematic_position_noise_m * inflation;
  S.diagonal().tail<3>() += k.kinematic_velocity_noise_mps * k.kinematic_velocity_noise_mps * inflation;
  S = 0.5 * (S + S.transpose()).eval();
  const Eigen::LLT<Mat6> llt(S);
  if (llt.info() != Eigen::Success) return false;
  // K = P H^T S^-1;  x += K y;  P -= K (P H^T)^T
  const KfGain K = llt.solve(PHt.transpose()).transpose();
  const KfVector x_new = x_ + K * y;
  KfMatrix P_new = P_ - K * PHt.transpose();
  P_new = 0.5 * (P_new + P_new.transpose()).eval();
  if (!x_new.allFinite() || !P_new.allFinite()) return false;
  x_ = x_new;
  P_ = P_new;
  return true;
}

bool PositionVelocityFilter::update_foot_height(int leg, double z, double sigma) {
  if (!initialised_ || leg < 0 || leg >= kNumLegs || !std::isfinite(z) || !(sigma > 0.0)) return false;
  const int i = kf_foot(leg) + 2;  // H = e_i
  const double s = P_(i, i) + sigma * sigma;
  const KfVector K = P_.col(i) / s;
  const KfVector x_new = x_ + K * (z - x_(i));
  KfMatrix P_new = P_ - K * P_.row(i);
  P_new = 0.5 * (P_new + P_new.transpose()).eval();
  if (!x_new.allFinite() || !P_new.allFinite()) return false;
  x_ = x_new;
  P_ = P_new;
  return true;
}

}  // namespace cmpc
