#include "cmpc/control/locomotion_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cmpc/control/contact_state.hpp"
#include "cmpc/control/leg_control.hpp"
#include "cmpc/control/swing_trajectory.hpp"
#include "cmpc/math/rotation.hpp"
#include "cmpc/plan/mpc_problem.hpp"

namespace cmpc {

namespace {

constexpr double kTickS = 0.001;
constexpr double kTouchdownBandM = 0.03;
constexpr double kMaxGroundSlope = 0.7;  // |dz/dx| the ground estimate allows (35 deg)  // a late foot this close to the believed ground is down

double approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

Vec3 leg_vec(const Vec12& v, int leg) { return v.segment<3>(3 * leg); }

}  // namespace

LocomotionController::LocomotionController(const RobotModel& robot, const ControllerConfig& config,
                                           std::unique_ptr<Controller> startup)
    : robot_(robot), config_(config), startup_(std::move(startup)), scheduler_(config.gaits, GaitId::kStand),
      estimator_(robot, config.estimator) {
  for (int g = 0; g < kNumGaits; ++g) {
    MpcParams p = config_.mpc;
    p.horizon = config_.gaits[g].horizon_steps;
    p.dt_s = config_.gaits[g].mpc_dt_s();
    mpcs_[g] = std::make_unique<ConvexMpc>(p);
  }
  const ContactObserverParams obs{config_.contact.observer_gain_per_s, config_.contact.force_threshold_N};
  for (LegState& l : legs_) l.observer = ContactObserver(obs);
  command_.body_height_m = robot_.nominal_body_height_m;
  command_.swing_height_m = config_.leg.default_swing_height_m;
  if (!startup_) locomotion_ = true;
}

void LocomotionController::begin_locomotion(const BodyState& state) {
  locomotion_ = true;
  scheduler_ = GaitScheduler(config_.gaits, GaitId::kStand);
  for (LegState& l : legs_) {
    l.contact = true;
    l.touchdown_detected = false;
    l.foothold_world_m = l.p_foot_world_m;
  }
  double z = 0.0;
  for (const LegState& l : legs_) z += l.p_foot_world_m.z();
  ground_z_m_ = z / kNumLegs - robot_.foot_radius_m;
  ground_slope_ = 0.0;
  command_.body_height_m = state.p_world_m.z() - ground_z_m_;
  time_since_mpc_s_ = 1e9;
  plan_steps_ = 0;
  p_target_xy_m_ = state.p_world_m.head<2>();
  for (auto& m : mpcs_) m->reset_warm_start();
}

void LocomotionController::integrate_position_target(const BodyState& state, double dt) {
  // The commanded velocity integrated in the world: the MPC's x-y reference starts here rather
  // than at the measured position, so slow drift (model mismatch) is corrected by the x-y
  // position weight. The target stays within max_position_error_m of the body.
  const Vec3 v = heading_to_world(Vec3(command_.vx_mps, command_.vy_mps, 0.0), state.rpy_rad.z());
  p_target_xy_m_ += v.head<2>() * dt;
  const Eigen::Vector2d err = p_target_xy_m_ - state.p_world_m.head<2>();
  const double limit = config_.locomotion.max_position_error_m;
  if (err.norm() > limit) p_target_xy_m_ = state.p_world_m.head<2>() + err * (limit / err.norm());
}

void LocomotionController::filter_command(const OperatorCommand& c, double dt) {
  // Rate limits keep the MPC's reference reachable; the gait and heights pass through.
  const double dv = config_.locomotion.max_accel_mps2 * dt;
  command_.vx_mps = approach(command_.vx_mps, c.vx_mps, dv);
  command_.vy_mps = approach(command_.vy_mps, c.vy_mps, dv);
  command_.yaw_rate_radps = approach(command_.yaw_rate_radps, c.yaw_rate_radps, config_.locomotion.max_yaw_accel_radps2 * dt);
  command_.body_height_m = approach(command_.body_height_m, c.body_height_m, 0.2 * dt);
  command_.swing_height_m = c.swing_height_m;
  command_.stance_width_m = c.stance_width_m;
  command_.gait = c.gait;
}

void LocomotionController::update_leg_models(const SensorReadings& s, const BodyState& state) {
  const Vec3 g_body = state.R_body_to_world.transpose() * Vec3(0.0, 0.0, -robot_.gravity_mps2);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegState& l = legs_[leg];
    l.dq_radps = leg_vec(s.dq_radps, leg);
    compute_leg_dynamics(robot_, leg, leg_vec(s.q_rad, leg), l.dq_radps, g_body, l.dyn);
    l.p_foot_world_m = state.p_world_m + state.R_body_to_world * l.dyn.p_foot_body_m;
    l.observer.update(l.dyn, leg_vec(s.dq_radps, leg), l.tau_prev_Nm, state.R_body_to_world, kTickS);
  }
}

void LocomotionController::update_contacts(double dt) {
  const GaitParams& gait = scheduler_.gait();
  const ContactStateParams params{config_.contact.min_swing_phase, config_.leg.late_contact_reach_speed_mps,
                                  config_.leg.max_late_reach_m};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegState& l = legs_[leg];
    const LegPhase lp = scheduler_.leg(leg);
    ContactObservation obs;
    obs.scheduled_stance = lp.stance;
    obs.phase = lp.phase;
    obs.leg_can_land = gait.stance_fractions[leg] > 0.0;
    obs.force_contact = l.observer.in_contact();
    obs.near_ground = l.p_foot_world_m.z() < ground_z_m_ + robot_.foot_radius_m + kTouchdownBandM;
    // in stance the observer's force is the ground's reaction to what the leg is commanded
    const ContactDetectorParams& cp = config_.contact;
    const double f_cmd_z = f_cmd_world_N_[leg].z();
    const bool pushing_on_nothing = l.contact && f_cmd_z > cp.lost_contact_min_force_N &&
                                    l.observer.force_world_N().z() < cp.lost_contact_force_ratio * f_cmd_z;
    l.force_missing_s = pushing_on_nothing ? l.force_missing_s + dt : 0.0;
    obs.ground_force_missing = l.force_missing_s >= cp.lost_contact_time_s - 1e-9;
    LegContactState state{l.contact, l.touchdown_detected, l.late_reach_m};
    const ContactEvent event = update_contact_state(params, obs, dt, state);
    if (event == ContactEvent::kLiftOff) {
      l.p_liftoff_world_m = l.p_foot_world_m;
      l.observer.reset(l.dyn, l.dq_radps);
    }
    if (event == ContactEvent::kLostContact) {
      l.force_missing_s = 0.0;
      l.observer.reset(l.dyn, l.dq_radps);
    }
    l.contact = state.contact;
    l.touchdown_detected = state.touchdown_detected;
    l.late_reach_m = state.late_reach_m;
  }
}

void LocomotionController::update_ground_height(double dt) {
  // The ground the feet have felt (blind: proprioception only): a line z = a + b dx along the
  // heading through the stance feet (dx: forward distance from the COM), low-passed over 100 ms.
  // a is the ground under the COM; b the slope (stairs, ramps). One foot, or feet side by side,
  // update a with the last slope.
  const double yaw = state_.rpy_rad.z();
  const double c = std::cos(yaw), s = std::sin(yaw);
  double sx = 0, sz = 0, sxx = 0, sxz = 0;
  int n = 0;
  for (const LegState& l : legs_) {
    if (!l.contact) continue;
    const Vec3 rel = l.p_foot_world_m - state_.p_world_m;
    const double dx = c * rel.x() + s * rel.y();
    const double z = l.p_foot_world_m.z() - robot_.foot_radius_m;
    sx += dx;
    sz += z;
    sxx += dx * dx;
    sxz += dx * z;
    ++n;
  }
  if (n == 0) return;
  const double alpha = std::min(1.0, dt / 0.1);
  const double var = sxx / n - (sx / n) * (sx / n);
  if (n >= 2 && var > 0.01) {  // feet at least ~0.2 m apart fore-aft
    const double slope = std::clamp((sxz / n - (sx / n) * (sz / n)) / var, -kMaxGroundSlope, kMaxGroundSlope);
    ground_slope_ += alpha * (slope - ground_slope_);
  }
  const double a = sz / n - ground_slope_ * sx / n;
  ground_z_m_ += alpha * (a - ground_z_m_);
}

BodyMotionCommand LocomotionController::motion_command() const {
  BodyMotionCommand cmd;
  cmd.v_heading_mps = Vec3(command_.vx_mps, command_.vy_mps, 0.0);
  cmd.yaw_rate_radps = command_.yaw_rate_radps;
  cmd.z_world_m = ground_z_m_ + command_.body_height_m;
  const double max_pitch = config_.locomotion.max_pitch_reference_deg * std::numbers::pi / 180.0;
  cmd.pitch_rad = std::clamp(-std::atan(ground_slope_) * config_.locomotion.pitch_follows_slope, -max_pitch,
                             max_pitch);  // nose up when climbing
  // Going down (the felt ground falls in the direction of travel) with the pitch clamped below the
  // slope, the downhill hips sit higher above the plane than the body height, by hip_x times the
  // slope the pitch does not follow: a blind foot then cannot reach the next step down (the knee
  // straightens in the air). Lowering the COM by that keeps the downhill hips at the body height;
  // the uphill legs bend more. Not when climbing: there the trailing feet are on steps already felt.
  const double travel_x = command_.vx_mps;
  if (ground_slope_ * travel_x < 0.0) {
    const double unfollowed = std::max(0.0, std::abs(ground_slope_) - std::tan(std::abs(cmd.pitch_rad)));
    const double hip_x_m = std::abs(robot_.p_abad_body_m[travel_x > 0.0 ? kFrontRight : kHindRight].x());
    cmd.z_world_m -= config_.locomotion.lower_on_descent * hip_x_m * unfollowed;
  }
  return cmd;
}

void LocomotionController::plan_footholds(const BodyState& state) {
  std::array<Vec3, kNumLegs> nominal = robot_.p_foot_nominal_body_m;
  if (command_.stance_width_m > 0.0)
    for (int leg = 0; leg < kNumLegs; ++leg) nominal[leg].y() = leg_side_sign(leg) * 0.5 * command_.stance_width_m;
  std::array<Vec3, kNumLegs> footholds;
  cmpc::plan_footholds(scheduler_.gait(), scheduler_.phase(), config_.footholds, nominal, state, motion_command(),
                       command_.body_height_m, ground_z_m_ + robot_.foot_radius_m - config_.leg.touchdown_depth_m, robot_.gravity_mps2, footholds,
                       ground_slope_ * config_.locomotion.footholds_follow_slope);
  // Blind: no foothold is planned higher than the highest foot on the ground by more than
  // max_rise_above_feet_m (the felt plane extrapolates a staircase past its top landing).
  double highest = -1e9;
  for (const LegState& l : legs_)
    if (l.contact) highest = std::max(highest, l.p_foot_world_m.z());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    legs_[leg].foothold_world_m = footholds[leg];
    if (highest > -1e8)
      legs_[leg].foothold_world_m.z() = std::min(footholds[leg].z(), highest + config_.footholds.max_rise_above_feet_m);
  }
}

void LocomotionController::run_mpc(const BodyState& state) {
  const GaitId gid = scheduler_.current();
  const GaitParams& gait = scheduler_.gait();
  ConvexMpc& mpc = *mpcs_[static_cast<int>(gid)];
  const double dt = gait.mpc_dt_s();
  if (gid != mpc_gait_) mpc.reset_warm_start();
  PlanState plan;
  plan.body = state;
  plan.body.p_world_m.head<2>() = p_target_xy_m_;  // the reference's start; x0 keeps the measured state
  plan.measured_p_world_m = state.p_world_m;
  plan.command = motion_command();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    plan.contact_now[leg] = legs_[leg].contact;
    plan.p_foot_world_m[leg] = legs_[leg].p_foot_world_m;
    plan.foothold_world_m[leg] = legs_[leg].foothold_world_m;
  }
  build_mpc_input(gait, scheduler_.phase(), gait.horizon_steps, dt, config_.mpc.gravity_mps2, plan, mpc_input_);
  mpc_input_.warm_start_shift_steps = std::max(0, static_cast<int>(std::lround(time_since_mpc_s_ / dt)));
  if (infeasible_first_update_ >= 0 && mpc_updates_ >= infeasible_first_update_ &&
      mpc_updates_ - infeasible_first_update_ < infeasible_updates_)
    mpc.make_next_qp_infeasible();
  ++mpc_updates_;
  const MpcOutput& out = mpc.update(mpc_input_);
  mpc_gait_ = gid;
  mpc_solve_us_ = out.info.total_us;
  mpc_ran_ = true;
  const bool solved = out.info.status == MpcStatus::kOk || out.info.status == MpcStatus::kNoStanceFeet;
  const double budget_us =
      mpc_time_budget_us_ > 0.0 ? mpc_time_budget_us_ : config_.locomotion.mpc_update_period_s * 1e6;
  const bool overrun = out.info.total_us > budget_us;
  mpc_status_ = out.info.status;
  mpc_qp_status_ = out.info.qp_status;
  mpc_qp_failures_ += solved ? 0 : 1;
  mpc_overruns_ += overrun ? 1 : 0;
  // Without an explicit budget an overrun is only counted: simulated time waits for the solve,
  // and acting on wall-clock time would make runs depend on the machine's load.
  mpc_fault_ = !solved || (overrun && mpc_time_budget_us_ > 0.0);
  if (!mpc_fault_) {
    last_mpc_ = &out;
    f_cmd_world_N_ = out.f_world_N;
    plan_forces_world_N_ = out.forces_world_N;
    plan_steps_ = gait.horizon_steps;
    plan_dt_s_ = dt;
    time_since_plan_s_ = 0.0;
    mpc_consecutive_faults_ = 0;
  } else {
    ++mpc_consecutive_faults_;
    hold_previous_plan();
  }
  time_since_mpc_s_ = 0.0;
  replan_pending_ = false;
}

void LocomotionController::hold_previous_plan() {
  // A failed or late update: follow the last good plan at the step the time has reached (the
  // plan shifted in time; its last step repeats). The safety guard damps if this persists.
  if (plan_steps_ == 0) return;  // no plan yet: the previous forces stay
  const int step = std::min(plan_steps_ - 1, static_cast<int>(time_since_plan_s_ / plan_dt_s_));
  f_cmd_world_N_ = plan_forces_world_N_[step];
}

void LocomotionController::leg_torques(const BodyState& state, JointTorques& torques) {
  const Mat3& R = state.R_body_to_world;
  const GaitParams& gait = scheduler_.gait();
  const SwingGains gains{2.0 * std::numbers::pi * config_.leg.swing_natural_frequency_hz, config_.leg.swing_damping_ratio};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegState& l = legs_[leg];
    Vec3 tau;
    if (l.contact) {
      tau = stance_leg_torque(l.dyn, R, f_cmd_world_N_[leg], config_.leg.stance_damping_Ns_per_m);
    } else {
      const LegPhase lp = scheduler_.leg(leg);
      SwingPoint ref;
      if (gait.stance_fractions[leg] <= 0.0) {  // a leg held up: hover under the hip
        ref = swing_reference(l.foothold_world_m, l.foothold_world_m, command_.swing_height_m, 0.5, 1.0);
      } else if (lp.stance) {  // late: past the touch-down time, reach down
        ref.p_world_m = l.foothold_world_m - Vec3(0.0, 0.0, l.late_reach_m);
        ref.v_world_mps = Vec3(0.0, 0.0, -config_.leg.late_contact_reach_speed_mps);
      } else {
        // the shape for stepping over things comes in as the commanded swing height rises above
        // the default (none at the default, all of it from swing_shape_full_height_m)
        const double h0 = config_.leg.default_swing_height_m, h1 = config_.leg.swing_shape_full_height_m;
        const SwingShape shape{config_.leg.swing_apex_phase, config_.leg.swing_xy_start_phase,
                               config_.leg.swing_xy_end_phase, config_.leg.swing_shape_max_xy_speed_mps,
                               std::clamp((command_.swing_height_m - h0) / (h1 - h0), 0.0, 1.0)};
        ref = swing_reference(l.p_liftoff_world_m, l.foothold_world_m, command_.swing_height_m, lp.phase,
                              gait.swing_duration_s(leg), shape);
      }
      const Vec3 rel = ref.p_world_m - state.p_world_m;
      const Vec3 p_ref_body = R.transpose() * rel;
      const Vec3 v_ref_body = R.transpose() * (ref.v_world_mps - state.v_world_mps - state.omega_world_radps.cross(rel));
      const Vec3 a_ref_body = R.transpose() * ref.a_world_mps2;
      tau = swing_leg_torque(l.dyn, p_ref_body, v_ref_body, a_ref_body, gains);
    }
    const double limit = robot_.joint_torque_limit_Nm;
    for (int j = 0; j < 3; ++j) tau[j] = std::isfinite(tau[j]) ? std::clamp(tau[j], -limit, limit) : 0.0;
    torques.tau_Nm.segment<3>(3 * leg) = tau;
    l.tau_prev_Nm = tau;
  }
}

void LocomotionController::fill_telemetry(const BodyState& state, ControllerTelemetry& t) const {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    t.contact_scheduled[leg] = scheduler_.leg(leg).stance;
    t.touchdown_detected[leg] = legs_[leg].contact;
    t.f_world_N[leg] = legs_[leg].contact ? f_cmd_world_N_[leg] : Vec3::Zero();
    t.foothold_world_m[leg] = legs_[leg].foothold_world_m;
  }
  t.estimate = state;
  t.gait = scheduler_.current();
  t.mpc_solved_this_tick = mpc_ran_;
  t.mpc_solve_us = mpc_ran_ ? mpc_solve_us_ : 0.0;
  t.mpc_status = mpc_status_;
  t.mpc_qp_status = mpc_qp_status_;
  t.mpc_fault = mpc_fault_;
  t.mpc_consecutive_faults = mpc_consecutive_faults_;
  t.mpc_overruns = mpc_overruns_;
  t.mpc_qp_failures = mpc_qp_failures_;
  t.standing_up = false;
  t.safe_mode = false;
}

void LocomotionController::tick(const SensorReadings& sensors, const BodyState* ground_truth,
                                const OperatorCommand& command, JointTorques& torques, ControllerTelemetry& telemetry) {
  // estimate: a stance foot the ground is not pushing back on (the lost-contact test of the last
  // tick, update_contacts) is not used as a kinematic anchor
  EstimatorContacts contacts;
  for (int leg = 0; leg < kNumLegs; ++leg)
    contacts[leg] = {legs_[leg].contact && legs_[leg].force_missing_s <= 0.0, scheduler_.leg(leg).stance, scheduler_.leg(leg).time_left_s};
  state_ = ground_truth ? *ground_truth : estimator_.update(sensors, contacts, kTickS);
  update_leg_models(sensors, state_);
  if (!locomotion_) {
    startup_->tick(sensors, ground_truth, command, torques, telemetry);
    for (int leg = 0; leg < kNumLegs; ++leg) legs_[leg].tau_prev_Nm = torques.tau_Nm.segment<3>(3 * leg);
    telemetry.estimate = state_;
    if (telemetry.standing_up) return;
    begin_locomotion(state_);
  }
  mpc_ran_ = false;
  filter_command(command, kTickS);
  integrate_position_target(state_, kTickS);
  scheduler_.request(command_.gait);
  scheduler_.advance(kTickS);
  std::array<bool, kNumLegs> contact_before;
  for (int leg = 0; leg < kNumLegs; ++leg) contact_before[leg] = legs_[leg].contact;
  update_contacts(kTickS);
  // A contact change within min_replan_interval_s of the last update stays pending until then.
  for (int leg = 0; leg < kNumLegs; ++leg) replan_pending_ |= contact_before[leg] != legs_[leg].contact;
  update_ground_height(kTickS);
  plan_footholds(state_);
  time_since_mpc_s_ += kTickS;
  time_since_plan_s_ += kTickS;
  // Re-plan on schedule, and at once when a foot touches down or lifts off (early/late contact
  // changes which feet can push: Sec. II-D "immediately switches to stance").
  if (time_since_mpc_s_ >= config_.locomotion.mpc_update_period_s - 1e-9 ||
      (replan_pending_ && time_since_mpc_s_ >= config_.locomotion.min_replan_interval_s - 1e-9))
    run_mpc(state_);
  leg_torques(state_, torques);
  fill_telemetry(state_, telemetry);
}

}  // namespace cmpc
