#include "cmpc/estimate/state_estimator.hpp"

#include <algorithm>
#include <Eigen/LU>
#include <cmath>

#include "cmpc/math/rotation.hpp"
#include "cmpc/robot/leg_model.hpp"

namespace cmpc {

StateEstimator::StateEstimator(const RobotModel& robot, const EstimatorParams& params)
    : robot_(robot), params_(params), orientation_(params.orientation), kf_(params.kalman) {
  reset();
}

void StateEstimator::reset() {
  orientation_.reset();
  kf_ = PositionVelocityFilter(params_.kalman);
  meas_ = {};
  meas_ok_.fill(false);
  t_since_touchdown_s_.fill(1e9);  // feet that start in contact are fully trusted
  was_contact_.fill(true);
  trust_.fill(Vec3::Zero());
  slipping_.fill(false);
  foothold_world_m_.fill(Vec3::Zero());
  prior_state_.fill(0);
  prior_z_world_m_.fill(0.0);
  state_ = BodyState{};
}

void StateEstimator::leg_measurements(const SensorReadings& s, const EstimatorContacts& contacts, double dt) {
  const Mat3& R = orientation_.R_body_to_world();
  const Vec3& w_b = orientation_.omega_body_radps();
  const KalmanFilterParams& k = params_.kalman;
  const Vec3 r_up_world(0.0, 0.0, robot_.foot_radius_m);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegContactInfo& c = contacts[leg];
    // trust from the contact state and the schedule
    t_since_touchdown_s_[leg] = (c.contact && !was_contact_[leg]) ? 0.0 : t_since_touchdown_s_[leg] + dt;
    if (!c.contact && was_contact_[leg] && kf_.initialised()) foothold_world_m_[leg] = kf_.p_foot_world_m(leg);
    if (!c.contact) prior_state_[leg] = 0;
    was_contact_[leg] = c.contact;
    Vec3 trust = Vec3::Zero();
    if (c.contact) {
      const double out = c.scheduled_stance ? std::clamp(c.time_left_s / k.liftoff_ramp_s, 0.0, 1.0) : 1.0;
      const double in_xy = std::min(1.0, t_since_touchdown_s_[leg] / k.touchdown_ramp_s);
      const double in_z = std::min(1.0, t_since_touchdown_s_[leg] / k.vertical_settle_s);
      trust = Vec3(in_xy, in_xy, in_z) * out;
    }
    LegMeasurement& m = meas_[leg];
    const Vec3 q = s.q_rad.segment<3>(kJointsPerLeg * leg);
    const Vec3 dq = s.dq_radps.segment<3>(kJointsPerLeg * leg);
    meas_ok_[leg] = q.allFinite() && dq.allFinite();
    if (!meas_ok_[leg]) {
      ++rejected_legs_;
      m.trust.setZero();
      m.u_roll_world_mps.setZero();
      trust_[leg].setZero();
      continue;
    }
    const Vec3 p_b = foot_position_body(robot_, leg, q);
    const Mat3 J = foot_jacobian_body(robot_, leg, q);
    const Vec3 w_shank_b = shank_angular_velocity_body(w_b, q, dq);
    const Vec3 u_roll = (R * w_shank_b).cross(r_up_world);
    m.p_foot_rel_world_m = R * p_b;
    m.v_trunk_world_mps = -R * (J * dq + w_b.cross(p_b)) + u_roll;
    m.u_roll_world_mps = c.contact ? u_roll : Vec3::Zero();
    m.trust = trust;
    trust_[leg] = trust;
  }
}

void StateEstimator::detect_slips() {
  // A trusted foot whose leg implies a trunk velocity more than slip_velocity_mps off the
  // prediction is slipping (or not really down), provided another trusted foot agrees with the
  // prediction or the prediction itself is sure to well within the limit (its standard deviation
  // below a third of it: after a short flight, or a lone foot that touched an edge in the air);
  // otherwise the prediction is what is wrong (e.g. after a long IMU outage).
  const double limit = params_.kalman.slip_velocity_mps;
  const Vec3 v = kf_.v_world_mps();
  const double sigma_v = std::sqrt(kf_.P().diagonal().segment<3>(kKfVel).maxCoeff());
  const bool prediction_sure = sigma_v < limit / 3.0;
  bool any_agrees = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegMeasurement& m = meas_[leg];
    m.slipping = meas_ok_[leg] && m.trust.x() > 0.0 && (m.v_trunk_world_mps - v).norm() > limit;
    any_agrees |= meas_ok_[leg] && m.trust.x() > 0.0 && !m.slipping;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // a lone foot against a sure prediction: only a gross disagreement (a foot not on the ground)
    if (!any_agrees && (!prediction_sure || (meas_[leg].v_trunk_world_mps - v).norm() < 3.0 * limit))
      meas_[leg].slipping = false;
    slipping_[leg] = meas_[leg].slipping;
  }
}

void StateEstimator::initialise_kalman() {
  // the ground under the feet is z = 0; x-y start at the origin, at rest
  double z = 0.0;
  int n = 0;
  std::array<Vec3, kNumLegs> rel;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    rel[leg] = meas_ok_[leg] ? meas_[leg].p_foot_rel_world_m : Vec3::Zero();
    if (!meas_ok_[leg]) continue;
    z += -rel[leg].z() + robot_.foot_radius_m;
    ++n;
  }
  if (n == 0) return;  // no kinematics yet
  kf_.initialise(Vec3(0.0, 0.0, z / n), Vec3::Zero(), rel);
  for (int leg = 0; leg < kNumLegs; ++leg) foothold_world_m_[leg] = kf_.p_foot_world_m(leg);
}

double StateEstimator::predicted_foothold_z(int leg) const {
  const Vec3 foot = kf_.p_foot_world_m(leg);
  const double level = foothold_world_m_[leg].z();
  // the four points: this foot's previous foothold, the others' current (settled) or last ones
  std::array<Vec3, kNumLegs> pts;
  Vec3 centre = Vec3::Zero();
  for (int j = 0; j < kNumLegs; ++j) {
    pts[j] = (j != leg && prior_state_[j] != 0) ? kf_.p_foot_world_m(j) : foothold_world_m_[j];
    centre += pts[j] / kNumLegs;
  }
  // least squares z - zc = b (x - xc) + c (y - yc)
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  for (const Vec3& q : pts) {
    const Eigen::Vector2d d = (q - centre).head<2>();
    A += d * d.transpose();
    r += d * (q.z() - centre.z());
  }
  // the footholds must span the plane (about 0.1 m in both directions): det(A) >= (4 * 0.01)^2
  if (!(A.determinant() > 1.6e-3)) return level;
  const Eigen::Vector2d grad = A.inverse() * r;
  for (const Vec3& q : pts)
    if (std::abs(q.z() - centre.z() - grad.dot((q - centre).head<2>())) > params_.kalman.foothold_plane_tolerance_m)
      return level;
  const double plane = centre.z() + grad.dot((foot - centre).head<2>());
  // the plane only where it differs from the level guess (else the choice would follow the noise)
  const bool distinct = std::abs(plane - level) > params_.kalman.foothold_plane_tolerance_m;
  return distinct && std::abs(plane - foot.z()) < std::abs(level - foot.z()) ? plane : level;
}

const BodyState& StateEstimator::update(const SensorReadings& s, const EstimatorContacts& contacts, double dt) {
  const bool imu_ok = orientation_.update(s, dt);
  if (!imu_ok) ++rejected_imu_;
  if (!orientation_.initialised()) return state_;  // no valid IMU sample yet
  leg_measurements(s, contacts, dt);
  if (!kf_.initialised()) initialise_kalman();
  if (!kf_.initialised()) return state_;
  const bool accel_ok = imu_ok && s.accel_body_mps2.allFinite();
  const Vec3 a_world =
      accel_ok ? Vec3(orientation_.R_body_to_world() * s.accel_body_mps2 - Vec3(0.0, 0.0, robot_.gravity_mps2))
               : Vec3::Zero();
  kf_.predict(a_world, accel_ok, meas_, dt);
  detect_slips();
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (meas_ok_[leg] && !kf_.update_leg(leg, meas_[leg])) ++rejected_legs_;
  // ground prior (see the header): decided once per stance, when the foot has settled
  const KalmanFilterParams& k = params_.kalman;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!meas_ok_[leg] || meas_[leg].trust.z() < 1.0) continue;
    if (prior_state_[leg] == 0) {
      prior_z_world_m_[leg] = predicted_foothold_z(leg);
      prior_state_[leg] = std::abs(kf_.p_foot_world_m(leg).z() - prior_z_world_m_[leg]) < k.foothold_step_gate_m ? 1 : -1;
    }
    if (prior_state_[leg] == 1) kf_.update_foot_height(leg, prior_z_world_m_[leg], k.foothold_height_noise_m);
  }
  state_.p_world_m = kf_.p_world_m();
  state_.v_world_mps = kf_.v_world_mps();
  state_.R_body_to_world = orientation_.R_body_to_world();
  state_.rpy_rad = rpy_from_rotation(state_.R_body_to_world);
  state_.omega_world_radps = orientation_.omega_world_radps();
  return state_;
}

}  // namespace cmpc
