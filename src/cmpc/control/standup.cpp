#include "cmpc/control/standup.hpp"

#include <algorithm>

#include "cmpc/math/rotation.hpp"
#include "cmpc/robot/leg_model.hpp"

namespace cmpc {

namespace {

/// Quintic smoothstep s(x) and its derivative ds/dx on [0, 1] (zero velocity and acceleration at
/// both ends).
void smoothstep5(double x, double& s, double& ds) {
  x = std::clamp(x, 0.0, 1.0);
  s = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
  ds = 30.0 * x * x * (1.0 - x) * (1.0 - x);
}

}  // namespace

StandupController::StandupController(const RobotModel& robot, const StandupParams& params)
    : robot_(robot), params_(params) {
  for (int leg = 0; leg < kNumLegs; ++leg) q_nominal_[leg] = nominal_joint_angles(robot_, leg);
}

void StandupController::tick(const SensorReadings& sensors, const BodyState* ground_truth,
                             const OperatorCommand& /*command*/, JointTorques& torques, ControllerTelemetry& t) {
  if (!started_) {
    started_ = true;
    finished_ = false;
    t_start_s_ = sensors.t_s;
    q_start_ = sensors.q_rad;
    double distance = 0.0;  // already in the stance (`initial: standing`): nothing to rise
    for (int leg = 0; leg < kNumLegs; ++leg)
      distance = std::max(distance, (q_nominal_[leg] - q_start_.segment<3>(3 * leg)).cwiseAbs().maxCoeff());
    already_standing_ = distance < kAlreadyStanding_rad;
  }
  double s = 0.0, ds = 0.0;
  smoothstep5(already_standing_ ? 1.0 : (sensors.t_s - t_start_s_) / params_.duration_s, s, ds);
  const double s_dot = ds / params_.duration_s;
  progress_ = s;
  finished_ = finished_ || already_standing_ || sensors.t_s - t_start_s_ >= params_.duration_s;

  const Mat3 R = sensors.imu_quat_body_to_world.toRotationMatrix();
  const Vec3 g_body = R.transpose() * Vec3(0.0, 0.0, -robot_.gravity_mps2);
  const Vec3 f_foot_on_ground = (robot_.total_mass_kg() / kNumLegs) * g_body;  // pushes along gravity
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q = sensors.q_rad.segment<3>(3 * leg), dq = sensors.dq_radps.segment<3>(3 * leg);
    const Vec3 q0 = q_start_.segment<3>(3 * leg);
    const Vec3 q_des = q0 + s * (q_nominal_[leg] - q0);
    const Vec3 dq_des = s_dot * (q_nominal_[leg] - q0);
    LegDynamics dyn;
    compute_leg_dynamics(robot_, leg, q, Vec3::Zero(), g_body, dyn);
    Vec3 tau = params_.kp_Nm_per_rad * (q_des - q) + params_.kd_Nms_per_rad * (dq_des - dq) + dyn.g_Nm;
    if (params_.weight_feedforward) tau += s * dyn.J.transpose() * f_foot_on_ground;
    torques.tau_Nm.segment<3>(3 * leg) = tau;
  }
  t.standing_up = !finished_;
  t.gait = GaitId::kStand;
  t.mpc_solved_this_tick = false;
  t.mpc_solve_us = 0.0;
  t.safe_mode = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    t.contact_scheduled[leg] = true;
    t.touchdown_detected[leg] = true;
    t.f_world_N[leg] = -s * (R * f_foot_on_ground);
    t.foothold_world_m[leg] = Vec3::Zero();
  }
  fill_estimate(sensors, ground_truth, t);
}

void StandupController::fill_estimate(const SensorReadings& sensors, const BodyState* ground_truth,
                                      ControllerTelemetry& t) const {
  if (ground_truth != nullptr) {
    t.estimate = *ground_truth;
    return;
  }
  BodyState& e = t.estimate;
  e.R_body_to_world = sensors.imu_quat_body_to_world.toRotationMatrix();
  e.rpy_rad = rpy_from_rotation(e.R_body_to_world);
  e.omega_world_radps = e.R_body_to_world * sensors.gyro_body_radps;
  double height = 0.0;  // the feet are on flat ground under the trunk
  for (int leg = 0; leg < kNumLegs; ++leg)
    height -= (e.R_body_to_world * foot_position_body(robot_, leg, sensors.q_rad.segment<3>(3 * leg))).z();
  e.p_world_m = Vec3(0.0, 0.0, height / kNumLegs + robot_.foot_radius_m);
  e.v_world_mps = Vec3::Zero();
}

}  // namespace cmpc
