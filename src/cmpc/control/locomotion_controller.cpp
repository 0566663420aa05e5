#include "cmpc/control/locomotion_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cmpc/control/contact_state.hpp"
#include "cmpc/control/leg_control.hpp"
#include "cmpc/control/swing_trajectory.hpp"
#include "cmpc/math/rotation.hpp"
#include "cmpc/plan/mpc_problem.hpp"
#include "cmpc/plan/reference.hpp"
#include "cmpc/math/units.hpp"

namespace cmpc {

namespace {

// Times that are sums of ticks are compared with this slack (rounding of the sums).
constexpr double kTimeTolerance_s = 1e-9;
// A leg the gait holds up (stance fraction 0) hovers at the apex of a swing from its foothold to
// itself: phase 0.5 of a swing of any duration (1 s here; the apex's velocity is zero).
constexpr double kHoverPhase = 0.5;
constexpr double kHoverSwingDuration_s = 1.0;

double valid_tick_period(double tick_period_s, const LocomotionParams& p) {
  if (!(std::isfinite(tick_period_s) && tick_period_s > 0.0 && tick_period_s <= p.mpc_update_period_s))
    throw std::invalid_argument("LocomotionController: the tick period must be a positive number of seconds, at "
                                "most locomotion.mpc_update_period_s (" +
                                std::to_string(p.mpc_update_period_s) + " s); got " + std::to_string(tick_period_s));
  return tick_period_s;
}

Vec3 leg_vec(const Vec12& v, int leg) { return v.segment<3>(3 * leg); }

}  // namespace

LocomotionController::LocomotionController(const RobotModel& robot, const ControllerConfig& config,
                                           std::unique_ptr<Controller> startup, double tick_period_s)
    : robot_(robot),
      config_(config),
      tick_s_(valid_tick_period(tick_period_s, config.locomotion)),
      startup_(std::move(startup)),
      scheduler_(config.gaits, GaitId::kStand),
      supervisor_(config.locomotion.mpc_update_period_s),
      estimator_(robot, config.estimator),
      friction_(initial_friction_estimate(config.friction, config.mpc.mu)) {
  for (int g = 0; g < kNumGaits; ++g) {
    MpcParams p = config_.mpc;
    p.horizon = mpc_horizon_steps(config_.mpc, config_.gaits[g]);
    p.dt_s = config_.gaits[g].mpc_dt_s();
    mpcs_[g] = std::make_unique<ConvexMpc>(p);
  }
  const ContactObserverParams obs{config_.contact.observer_gain_per_s, config_.contact.force_threshold_N};
  for (LegState& l : legs_) l.observer = ContactObserver(obs);
  filter_.command.body_height_m = robot_.nominal_body_height_m;
  filter_.command.swing_height_m = config_.leg.default_swing_height_m;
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
  ground_ = level_ground_under_feet(ground_feet());
  friction_ = initial_friction_estimate(config_.friction, config_.mpc.mu);
  filter_.command.body_height_m = state.p_world_m.z() - ground_.z_m;
  time_since_mpc_s_ = kNever_s;
  supervisor_.forget_plan();
  filter_.p_target_xy_m = state.p_world_m.head<2>();
  guard_ = settled_guard_state(config_.transitions);
  for (auto& m : mpcs_) m->reset_warm_start();
}

void LocomotionController::update_leg_models(const SensorReadings& s, const BodyState& state) {
  const Vec3 g_body = state.R_body_to_world.transpose() * Vec3(0.0, 0.0, -robot_.gravity_mps2);
  // the contact observer's gravity: the nominal one, or minus the trunk's specific force (the
  // accelerometer's reading, low-passed: about 0 in flight, when trunk and legs fall together)
  const double filter_s = config_.contact.observer_gravity_filter_s;
  if (filter_s > 0.0) {
    if (!specific_force_lp_started_) {
      specific_force_lp_body_mps2_ = -g_body;  // at rest
      specific_force_lp_started_ = true;
    }
    if (s.imu_valid && s.accel_body_mps2.allFinite())
      specific_force_lp_body_mps2_ += std::min(1.0, tick_s_ / filter_s) * (s.accel_body_mps2 - specific_force_lp_body_mps2_);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegState& l = legs_[leg];
    l.dq_radps = leg_vec(s.dq_radps, leg);
    compute_leg_dynamics(robot_, leg, leg_vec(s.q_rad, leg), l.dq_radps, g_body, l.dyn);
    const Vec3 r_world_m = state.R_body_to_world * l.dyn.p_foot_body_m;
    l.p_foot_world_m = state.p_world_m + r_world_m;
    // the ground contact point's velocity: the foot centre's minus the foot sphere's rolling
    const Mat3& R = state.R_body_to_world;
    const Vec3 w_shank_world =
        R * shank_angular_velocity_body(R.transpose() * state.omega_world_radps, leg_vec(s.q_rad, leg), l.dq_radps);
    const Vec3 v_centre_world = state.v_world_mps + state.omega_world_radps.cross(r_world_m) + R * l.dyn.v_foot_body_mps;
    l.v_foot_world_mps = v_centre_world - w_shank_world.cross(Vec3(0.0, 0.0, robot_.foot_radius_m));
    const Vec3 g_observer_Nm =
        filter_s > 0.0 ? gravity_torques_Nm(robot_, leg, leg_vec(s.q_rad, leg), -specific_force_lp_body_mps2_) : l.dyn.g_Nm;
    l.observer.update(l.dyn, g_observer_Nm, l.dq_radps, l.tau_prev_Nm, state.R_body_to_world, tick_s_);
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
    const ContactDetectorParams& cp = config_.contact;
    obs.near_ground = l.p_foot_world_m.z() < ground_height_at_m(ground_, state_.p_world_m, state_.rpy_rad.z(),
                                                                l.p_foot_world_m) +
                                                 robot_.foot_radius_m + cp.touchdown_band_m;
    // in stance the observer's force is the ground's reaction to what the leg is commanded
    const double f_cmd_z = f_cmd_world_N_[leg].z();
    const bool pushing_on_nothing = l.contact && f_cmd_z > cp.lost_contact_min_force_N &&
                                    l.observer.force_world_N().z() < cp.lost_contact_force_ratio * f_cmd_z;
    l.force_missing_s = pushing_on_nothing ? l.force_missing_s + dt : 0.0;
    obs.ground_force_missing = l.force_missing_s >= cp.lost_contact_time_s - kTimeTolerance_s;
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
    l.time_in_contact_s = state.contact ? (l.contact ? l.time_in_contact_s + dt : 0.0) : 0.0;
    l.contact = state.contact;
    l.touchdown_detected = state.touchdown_detected;
    l.late_reach_m = state.late_reach_m;
  }
}

GroundFeet LocomotionController::ground_feet() const {
  GroundFeet feet;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    feet.p_foot_world_m[leg] = legs_[leg].p_foot_world_m;
    feet.contact[leg] = legs_[leg].contact;
    feet.bearing[leg] = legs_[leg].observer.in_contact() &&
                        legs_[leg].time_in_contact_s >= config_.ground_plane.bearing_after_s &&
                        legs_[leg].v_foot_world_mps.norm() < config_.ground_plane.bearing_max_speed_mps;
  }
  feet.foot_radius_m = robot_.foot_radius_m;
  return feet;
}

void LocomotionController::update_friction(double dt) {
  std::array<FrictionFoot, kNumLegs> feet;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegState& l = legs_[leg];
    const LegPhase lp = scheduler_.leg(leg);
    const bool sliding = contact_point_sliding(config_.friction, l.v_foot_world_mps);
    feet[leg] = FrictionFoot{l.contact, l.time_in_contact_s, lp.stance ? lp.time_left_s : 0.0, sliding,
                             f_cmd_world_N_[leg]};
  }
  update_friction_estimate(config_.friction, config_.mpc.mu, config_.mpc.body.mass_kg * config_.mpc.gravity_mps2, feet, dt,
                           friction_, ground_normal_world(ground_));
}

void LocomotionController::update_ground_plane(double dt) {
  cmpc::update_ground_plane(config_.ground_plane, ground_feet(), state_.p_world_m, state_.rpy_rad.z(), dt, ground_);
}

void LocomotionController::guard(const OperatorCommand& raw) {
  GuardInput in;
  in.running = scheduler_.current();
  const Vec3& v = state_.v_world_mps;
  const Vec3 v_heading = world_to_heading(v, state_.rpy_rad.z());
  in.vx_mps = v_heading.x();
  in.vy_mps = v_heading.y();
  in.yaw_rate_radps = state_.omega_world_radps.z();
  capture_margin_m_ = 0.0;
  if (in.running == GaitId::kStand) {
    std::array<Vec3, kNumLegs> feet;
    for (int leg = 0; leg < kNumLegs; ++leg) feet[leg] = legs_[leg].p_foot_world_m;
    capture_margin_m_ = capture_point_margin_m(feet, state_.p_world_m, v, state_.p_world_m.z() - ground_.z_m,
                                               robot_.gravity_mps2, config_.transitions.capture_margin_m);
  }
  in.capture_margin_m = capture_margin_m_;
  in.followed_vx_mps = filter_.command.vx_mps;
  in.followed_vy_mps = filter_.command.vy_mps;
  in.followed_yaw_rate_radps = filter_.command.yaw_rate_radps;
  in.speed_scale = config_.transitions.envelope_follows_friction
                       ? std::min(1.0, friction_.mu / config_.transitions.envelope_full_speed_mu)
                       : 1.0;
  in.ground_tilt_deg = ground_.tilted ? ground_tilt_rad(ground_) * 180.0 / kPi : 0.0;
  guard_command(config_.transitions, config_.gaits, config_.envelope, in, raw, tick_s_, guard_, guard_out_);
}

BodyMotionCommand LocomotionController::motion_command() const {
  BodyMotionCommand cmd;
  cmd.v_heading_mps = Vec3(filter_.command.vx_mps, filter_.command.vy_mps, 0.0);
  cmd.yaw_rate_radps = filter_.command.yaw_rate_radps;
  cmd.z_world_m = ground_.z_m + filter_.command.body_height_m;
  const double max_pitch = config_.locomotion.max_pitch_reference_deg * kPi / 180.0;
  cmd.pitch_rad = std::clamp(-std::atan(ground_.slope) * config_.locomotion.pitch_follows_slope, -max_pitch,
                             max_pitch);  // nose up when climbing
  // Going down (the felt ground falls in the direction of travel) with the pitch clamped below the
  // slope, the downhill hips sit higher above the plane than the body height, by hip_x times the
  // slope the pitch does not follow: a blind foot then cannot reach the next step down (the knee
  // straightens in the air). Lowering the COM by that keeps the downhill hips at the body height;
  // the uphill legs bend more. Not when climbing: there the trailing feet are on steps already felt.
  const double travel_x = filter_.command.vx_mps;
  if (ground_.slope * travel_x < 0.0) {
    const double unfollowed = std::max(0.0, std::abs(ground_.slope) - std::tan(std::abs(cmd.pitch_rad)));
    const double hip_x_m = std::abs(robot_.p_abad_body_m[travel_x > 0.0 ? kFrontRight : kHindRight].x());
    cmd.z_world_m -= config_.locomotion.lower_on_descent * hip_x_m * unfollowed;
  }
  return cmd;
}

void LocomotionController::plan_footholds(const BodyState& state) {
  std::array<Vec3, kNumLegs> nominal = robot_.p_foot_nominal_body_m;
  if (filter_.command.stance_width_m > 0.0)
    for (int leg = 0; leg < kNumLegs; ++leg) nominal[leg].y() = leg_side_sign(leg) * 0.5 * filter_.command.stance_width_m;
  FootholdRequest request;
  request.phase = scheduler_.phase();
  request.nominal_feet_body_m = nominal;
  request.body = state;
  request.command = motion_command();
  request.body_height_m = filter_.command.body_height_m;
  request.ground_z_m = ground_.z_m + robot_.foot_radius_m - config_.leg.touchdown_depth_m;
  request.ground_slope = ground_.slope * config_.locomotion.footholds_follow_slope;
  request.ground_slope_cross = ground_.slope_cross * config_.locomotion.footholds_follow_slope;
  request.gravity_mps2 = robot_.gravity_mps2;
  std::array<Vec3, kNumLegs> footholds;
  cmpc::plan_footholds(scheduler_.gait(), config_.footholds, request, footholds);
  // Blind: no foothold is planned higher than the highest foot on the ground by more than
  // max_rise_above_feet_m (the felt plane extrapolates a staircase past its top landing).
  bool any_contact = false;
  double highest = 0.0;
  for (const LegState& l : legs_) {
    if (!l.contact) continue;
    highest = any_contact ? std::max(highest, l.p_foot_world_m.z()) : l.p_foot_world_m.z();
    any_contact = true;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    legs_[leg].foothold_world_m = footholds[leg];
    if (any_contact)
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
  plan.body.p_world_m.head<2>() = filter_.p_target_xy_m;  // the reference's start; x0 keeps the measured state
  plan.measured_p_world_m = state.p_world_m;
  plan.command = motion_command();
  plan.com_offset_world_m = state.R_body_to_world * config_.mpc_com_body_m;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    plan.contact_now[leg] = legs_[leg].contact;
    plan.p_foot_world_m[leg] = legs_[leg].p_foot_world_m;
    plan.foothold_world_m[leg] = legs_[leg].foothold_world_m;
  }
  const int horizon = mpc_horizon_steps(config_.mpc, gait);
  build_mpc_input(gait, scheduler_.phase(), horizon, dt, config_.mpc.gravity_mps2, plan, mpc_input_);
  mpc_input_.warm_start_shift_steps = std::max(0, static_cast<int>(std::lround(time_since_mpc_s_ / dt)));
  mpc_input_.friction_scale = std::min(1.0, friction_.mu / config_.mpc.mu);
  mpc_input_.ground_normal_world = ground_normal_world(ground_);
  const MpcOutput& out = supervisor_.update(mpc, mpc_input_, horizon, dt, f_cmd_world_N_);
  mpc_gait_ = gid;
  mpc_solve_us_ = out.info.total_us;
  mpc_ran_ = true;
  time_since_mpc_s_ = 0.0;
  replan_pending_ = false;
}

void LocomotionController::leg_torques(const BodyState& state, JointTorques& torques) {
  const Mat3& R = state.R_body_to_world;
  const GaitParams& gait = scheduler_.gait();
  const SwingGains gains{2.0 * kPi * config_.leg.swing_natural_frequency_hz, config_.leg.swing_damping_ratio};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegState& l = legs_[leg];
    Vec3 tau;
    if (l.contact) {
      tau = stance_leg_torque(l.dyn, R, f_cmd_world_N_[leg], config_.leg.stance_damping_Ns_per_m);
    } else {
      const LegPhase lp = scheduler_.leg(leg);
      SwingPoint ref;
      if (gait.stance_fractions[leg] <= 0.0) {  // a leg held up: hover under the hip
        ref = swing_reference(l.foothold_world_m, l.foothold_world_m, filter_.command.swing_height_m, kHoverPhase,
                              kHoverSwingDuration_s);
      } else if (lp.stance) {  // late: past the touch-down time, reach down
        ref.p_world_m = l.foothold_world_m - Vec3(0.0, 0.0, l.late_reach_m);
        ref.v_world_mps = Vec3(0.0, 0.0, -config_.leg.late_contact_reach_speed_mps);
      } else {
        // the shape for stepping over things comes in as the commanded swing height rises above
        // the default (none at the default, all of it from swing_shape_full_height_m)
        const double h0 = config_.leg.default_swing_height_m, h1 = config_.leg.swing_shape_full_height_m;
        const SwingShape shape{config_.leg.swing_apex_phase, config_.leg.swing_xy_start_phase,
                               config_.leg.swing_xy_end_phase, config_.leg.swing_shape_max_xy_speed_mps,
                               std::clamp((filter_.command.swing_height_m - h0) / (h1 - h0), 0.0, 1.0)};
        ref = swing_reference(l.p_liftoff_world_m, l.foothold_world_m, filter_.command.swing_height_m, lp.phase,
                              gait.swing_duration_s(leg), shape);
      }
      const Vec3 rel = ref.p_world_m - state.p_world_m;
      const Vec3 p_ref_body = R.transpose() * rel;
      const Vec3 v_ref_body = R.transpose() * (ref.v_world_mps - state.v_world_mps - state.omega_world_radps.cross(rel));
      const Vec3 a_ref_body = R.transpose() * ref.a_world_mps2;
      tau = swing_leg_torque(l.dyn, p_ref_body, v_ref_body, a_ref_body, gains);
    }
    const Vec3& limit = robot_.joint_torque_limit_Nm;
    for (int j = 0; j < 3; ++j) tau[j] = std::isfinite(tau[j]) ? std::clamp(tau[j], -limit[j], limit[j]) : 0.0;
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
  t.friction_mu = friction_.mu;
  t.friction_slips = friction_.slips;
  supervisor_.report(t);
  t.guard_flags = guard_out_.flags;
  t.guard_gait = guard_out_.command.gait;
  t.guard_vx_mps = guard_out_.command.vx_mps;
  t.guard_vy_mps = guard_out_.command.vy_mps;
  t.guard_yaw_rate_radps = guard_out_.command.yaw_rate_radps;
  t.capture_margin_m = capture_margin_m_;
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
  state_ = ground_truth ? *ground_truth : estimator_.update(sensors, contacts, tick_s_);
  update_leg_models(sensors, state_);
  if (!locomotion_) {
    startup_->tick(sensors, ground_truth, command, torques, telemetry);
    for (int leg = 0; leg < kNumLegs; ++leg) legs_[leg].tau_prev_Nm = torques.tau_Nm.segment<3>(3 * leg);
    telemetry.estimate = state_;
    telemetry.friction_mu = friction_.mu;
    if (telemetry.standing_up) return;
    begin_locomotion(state_);
  }
  mpc_ran_ = false;
  guard(command);
  CommandFilterParams filter_params = config_.locomotion.command_filter;
  filter_params.max_accel_mps2 = std::min(filter_params.max_accel_mps2, scheduler_.gait().max_accel_mps2);
  filter_command(filter_params, guard_out_.command, state_, tick_s_, filter_);
  scheduler_.request(filter_.command.gait);
  scheduler_.advance(tick_s_);
  std::array<bool, kNumLegs> contact_before;
  for (int leg = 0; leg < kNumLegs; ++leg) contact_before[leg] = legs_[leg].contact;
  update_contacts(tick_s_);
  // A contact change within min_replan_interval_s of the last update stays pending until then.
  for (int leg = 0; leg < kNumLegs; ++leg) replan_pending_ |= contact_before[leg] != legs_[leg].contact;
  update_ground_plane(tick_s_);
  update_friction(tick_s_);
  plan_footholds(state_);
  time_since_mpc_s_ += tick_s_;
  supervisor_.advance(tick_s_);
  // Re-plan on schedule, and at once when a foot touches down or lifts off (early/late contact
  // changes which feet can push: Sec. II-D "immediately switches to stance").
  if (time_since_mpc_s_ >= config_.locomotion.mpc_update_period_s - kTimeTolerance_s ||
      (replan_pending_ && time_since_mpc_s_ >= config_.locomotion.min_replan_interval_s - kTimeTolerance_s))
    run_mpc(state_);
  leg_torques(state_, torques);
  fill_telemetry(state_, telemetry);
}

}  // namespace cmpc
