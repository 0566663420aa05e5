#include "cmpc/config/controller_file.hpp"

#include <fstream>
#include <stdexcept>

#include "cmpc/config/envelope_file.hpp"
#include "cmpc/config/reader.hpp"
#include "cmpc/control/gait_scaling.hpp"
#include "cmpc/control/mpc_model.hpp"

namespace cmpc {

namespace config {

namespace {

// --- custom fields of the `mpc:` section ---------------------------------------------------------

void read_inertia(const YamlMap& m, const std::string& key, MpcModelSettings& out) {
  const Vec3 I = m.vec3(key);
  if ((I.array() <= 0.0).any() || !I.allFinite()) m.fail(key, "expected three positive numbers [Ixx, Iyy, Izz] (kg m^2)");
  out.inertia_body_kgm2 = I;
}
bool same_inertia(const MpcModelSettings& a, const MpcModelSettings& b) { return a.inertia_body_kgm2 == b.inertia_body_kgm2; }

void read_com(const YamlMap& m, const std::string& key, MpcModelSettings& out) {
  const Vec3 c = m.vec3(key);
  if (!c.allFinite() || c.cwiseAbs().maxCoeff() > 1.0) m.fail(key, "expected three numbers [x, y, z] within 1 m (m)");
  out.com_body_m = c;
}
bool same_com(const MpcModelSettings& a, const MpcModelSettings& b) { return a.com_body_m == b.com_body_m; }

void read_weights(const YamlMap& m, const std::string& key, MpcParams& out) {
  const YamlMap w = m.map(key);
  w.check_keys({"theta", "p", "omega", "v"});
  const std::pair<const char*, int> blocks[] = {{"theta", kTheta}, {"p", kPos}, {"omega", kOmega}, {"v", kVel}};
  out.weights.setZero();
  for (const auto& [name, offset] : blocks) {
    const Vec3 v = w.vec3(name);
    if ((v.array() < 0.0).any()) w.fail(name, "expected three numbers >= 0");
    out.weights.segment<3>(offset) = v;
  }
}

void read_solver(const YamlMap& m, const std::string& key, MpcParams& out) {
  const std::string name = m.string(key);
  if (!parse_qp_solver_name(name, &out.solver))
    m.fail(key, std::string("expected ") + kQpSolverNames + ", got '" + name + "'");
}
bool same_solver(const MpcParams& a, const MpcParams& b) { return a.solver == b.solver; }

void read_structure(const YamlMap& m, const std::string& key, MpcParams& out) {
  const std::string name = m.string(key);
  if (!parse_qp_structure_name(name, &out.structure))
    m.fail(key, std::string("expected ") + kQpStructureNames + ", got '" + name + "'");
}
bool same_structure(const MpcParams& a, const MpcParams& b) { return a.structure == b.structure; }

// --- the tables -----------------------------------------------------------------------------------

const FieldTable<MpcModelSettings>& mpc_model_fields() {
  using M = MpcModelSettings;
  static const FieldTable<M> t = {
      {"mass_kg", &M::mass_kg, "kg", left_open(0, 1000),
       "mass of the MPC's single rigid body (unset: the robot's total mass)"},
      {"inertia_body_kgm2", CustomField<M>{read_inertia, same_inertia, "[Ixx, Iyy, Izz], each > 0"}, "kg m^2", {},
       "its rotational inertia about the COM, body frame, diagonal (unset: the whole robot's at the nominal stance, "
       "products included)",
       kOptional},
      {"com_body_m", CustomField<M>{read_com, same_com, "[x, y, z] within 1 m"}, "m", {},
       "its COM from the trunk's body origin, body frame: the lever arms r_i start there (unset: the whole robot's "
       "at the nominal stance)",
       kOptional},
      {"f_max_N", &M::f_max_N, "N", at_least(0),
       "largest normal force of a stance foot (eq. 22), >= f_min_N (unset: 70% of what the weakest leg's joint "
       "torque limits hold at the nominal stance)"},
  };
  return t;
}

const FieldTable<MpcParams>& mpc_fields() {
  static const FieldTable<MpcParams> t = {
      {"gravity_mps2", &MpcParams::gravity_mps2, "m/s^2", above(0), "|g_z| of the MPC's model"},
      {"mu", &MpcParams::mu, "", above(0), "friction coefficient of the square pyramid (eqs. 23-24)"},
      {"f_min_N", &MpcParams::f_min_N, "N", at_least(0), "least normal force of a stance foot (eq. 22)"},
      {"alpha", &MpcParams::alpha, "", above(0), "force weight, K = alpha I (eq. 28)"},
      {"weights", CustomField<MpcParams>{read_weights, nullptr, "{theta, p, omega, v: three numbers >= 0 each}"}, "",
       {}, "diagonal state weights L (eq. 28), order [Theta, p, omega, v]"},
      {"solver", CustomField<MpcParams>{read_solver, same_solver, "least_distance, active_set or ipm"}, "", {},
       "the QP solver"},
      {"structure", CustomField<MpcParams>{read_structure, same_structure, "condensed, stagewise or auto"}, "", {},
       "the QP's form: the condensed H, the stage-wise Riccati factor (least_distance only), or auto: stage-wise "
       "from 25 force variables on (docs/benchmark.md)"},
      {"horizon_steps", &MpcParams::horizon_override_steps, "", closed(0, kMaxHorizon),
       "MPC steps for every gait, each at its own step (gaits.<name>.period_s / horizon_steps); 0: each gait's own "
       "gaits.<name>.horizon_steps (one cycle)"},
      {"qp_max_iterations", &MpcParams::qp_max_iterations, "", at_least(1), "iteration limit of the QP solver"},
      {"warm_start", &MpcParams::warm_start, "", {}, "seed each QP with the previous active set, shifted"},
  };
  return t;
}

const FieldTable<LegControlParams>& leg_fields() {
  using P = LegControlParams;
  static const FieldTable<P> t = {
      {"swing_natural_frequency_hz", &P::swing_natural_frequency_hz, "Hz", closed(0.1, 100),
       "omega of eq. (3): Kp_ii = omega^2 Lambda_ii"},
      {"swing_damping_ratio", &P::swing_damping_ratio, "", closed(0, 5), "Kd_ii = 2 zeta omega Lambda_ii"},
      {"stance_damping_Ns_per_m", &P::stance_damping_Ns_per_m, "N s/m", closed(0, 1e4),
       "foot-velocity damping in stance (paper: none)"},
      {"default_swing_height_m", &P::default_swing_height_m, "m", closed(0, 0.4), "swing apex height when not commanded"},
      {"late_contact_reach_speed_mps", &P::late_contact_reach_speed_mps, "m/s", closed(0, 5),
       "a foot not down at its touch-down time keeps reaching down this fast"},
      {"max_late_reach_m", &P::max_late_reach_m, "m", closed(0, 0.5), "a late foot is declared down after this far"},
      {"touchdown_depth_m", &P::touchdown_depth_m, "m", closed(0, 0.1),
       "swing feet aim this far below the believed ground"},
      {"swing_apex_phase", &P::swing_apex_phase, "", closed(0.1, 0.9), "fraction of the swing at the apex"},
      {"swing_xy_start_phase", &P::swing_xy_start_phase, "", closed(0, 0.5),
       "the foot's x-y motion starts at this fraction of the swing"},
      {"swing_xy_end_phase", &P::swing_xy_end_phase, "", closed(0.5, 1),
       "... and ends at this one (at least 0.2 after the start)"},
      {"swing_shape_max_xy_speed_mps", &P::swing_shape_max_xy_speed_mps, "m/s", closed(0.1, 100),
       "the swing shape gives way to the plain arc above this mean foot speed"},
      {"swing_shape_full_height_m", &P::swing_shape_full_height_m, "m", closed(0, 0.5),
       "the shape applies fully from this commanded swing height (above default_swing_height_m)"},
  };
  return t;
}

const FieldTable<FootholdParams>& foothold_fields() {
  using P = FootholdParams;
  static const FieldTable<P> t = {
      {"velocity_feedback_gain_s", &P::velocity_feedback_gain_s, "s", closed(0, 1), "k_v of eq. (33)"},
      {"centripetal_gain", &P::centripetal_gain, "", closed(0, 5), "scale of the turning term (0: off)"},
      {"max_step_from_hip_m", &P::max_step_from_hip_m, "m", closed(0.01, 1), "clamp of |p_des - p_hip| in x-y"},
      {"max_rise_above_feet_m", &P::max_rise_above_feet_m, "m", closed(0, 1),
       "footholds no higher than the highest stance foot + this"},
  };
  return t;
}

const FieldTable<ContactDetectorParams>& contact_fields() {
  using P = ContactDetectorParams;
  static const FieldTable<P> t = {
      {"observer_gain_per_s", &P::observer_gain_per_s, "1/s", closed(1, 1000),
       "generalized-momentum observer bandwidth"},
      {"force_threshold_N", &P::force_threshold_N, "N", closed(1, 1000),
       "estimated vertical ground force that means contact"},
      {"min_swing_phase", &P::min_swing_phase, "", closed(0, 1), "no early touch-down before this fraction of the swing"},
      {"lost_contact_force_ratio", &P::lost_contact_force_ratio, "", closed(0, 1),
       "a stance foot with less ground force than this fraction of the command ... (0: off)"},
      {"lost_contact_min_force_N", &P::lost_contact_min_force_N, "N", closed(0, 1000),
       "... while at least this much is commanded ..."},
      {"lost_contact_time_s", &P::lost_contact_time_s, "s", closed(0.001, 0.1), "... for this long is not on the ground"},
      {"touchdown_band_m", &P::touchdown_band_m, "m", closed(0, 0.2),
       "a late foot this close above the believed ground is declared down"},
      {"observer_gravity_filter_s", &P::observer_gravity_filter_s, "s", closed(0, 1),
       "the observer's gravity: 0 nominal g (trunk held still: in flight it reads the leg's weight); "
       "> 0 minus the accelerometer's specific force, low-passed with this time constant"},
  };
  return t;
}

const FieldTable<LocomotionParams>& locomotion_fields() {
  using P = LocomotionParams;
  static const FieldTable<P> t = {
      {"mpc_update_period_s", &P::mpc_update_period_s, "s", closed(0.005, 0.05), "MPC rate (the step is the gait's)"},
      {"min_replan_interval_s", &P::min_replan_interval_s, "s", closed(0.001, 0.05),
       "re-plan at a touch-down or lift-off at most this often"},
      {"pitch_follows_slope", &P::pitch_follows_slope, "", closed(0, 1), "0: level body (paper); 1: pitch with the ground"},
      {"footholds_follow_slope", &P::footholds_follow_slope, "", closed(0, 1),
       "0: footholds at the ground under the COM; 1: on the felt plane"},
      {"max_pitch_reference_deg", &P::max_pitch_reference_deg, "deg", closed(0, 45),
       "clamp of the slope-following pitch reference"},
      {"lower_on_descent", &P::lower_on_descent, "", closed(0, 2),
       "on a steeper descent, lower the COM by this fraction of what keeps the downhill hips high (0: off)"},
      {"gait_reference_body_height_m", &P::gait_reference_body_height_m, "m", closed(0.05, 2),
       "config/gaits.yaml's periods are for a robot of this nominal body height; a robot of height h runs them "
       "scaled by sqrt(h / this) (equal Froude number, control/gait_scaling.hpp)"},
  };
  return t;
}

/// The command filter's keys, in the `locomotion:` section with locomotion_fields().
const FieldTable<CommandFilterParams>& command_filter_fields() {
  using P = CommandFilterParams;
  static const FieldTable<P> t = {
      {"max_accel_mps2", &P::max_accel_mps2, "m/s^2", closed(0.1, 100), "command rate limit, forward and lateral"},
      {"max_yaw_accel_radps2", &P::max_yaw_accel_radps2, "rad/s^2", closed(0.1, 1000), "command rate limit, yaw"},
      {"max_body_height_rate_mps", &P::max_body_height_rate_mps, "m/s", closed(0.01, 10),
       "command rate limit, body height"},
      {"max_position_error_m", &P::max_position_error_m, "m", closed(0, 1),
       "the x-y reference starts at most this far from the body"},
  };
  return t;
}

const FieldTable<GroundPlaneParams>& ground_plane_fields() {
  using P = GroundPlaneParams;
  static const FieldTable<P> t = {
      {"filter_time_s", &P::filter_time_s, "s", closed(0.001, 10), "low-pass time constant of the ground height and slope"},
      {"max_slope", &P::max_slope, "", closed(0, 2), "clamp of the estimated |dz/dx| along the heading (0.7: 35 deg)"},
      {"min_fore_aft_variance_m2", &P::min_fore_aft_variance_m2, "m^2", closed(0, 1),
       "the stance feet's fore-aft variance below this keeps the last slope (feet too close fore-aft)"},
      {"tilt_enter_deg", &P::tilt_enter_deg, "deg", closed(0, 45),
       "the stance plane is used (slope and cross slope turning with the body, the friction pyramid leaning with it) above this tilt"},
      {"tilt_leave_deg", &P::tilt_leave_deg, "deg", closed(0, 45), "... and the stance line again below this (<= tilt_enter_deg)"},
      {"max_tilt_deg", &P::max_tilt_deg, "deg", closed(0, 90),
       "steeper is taken for stairs (level treads): the stance line is used"},
      {"bearing_after_s", &P::bearing_after_s, "s", closed(0, 1),
       "the stance plane reads a foot this long after its touch-down, while its force observer feels the ground"},
      {"bearing_max_speed_mps", &P::bearing_max_speed_mps, "m/s", closed(0, 10),
       "... and while it moves slower than this (not sliding, not swinging)"},
  };
  return t;
}

const FieldTable<FrictionEstimateParams>& friction_fields() {
  using P = FrictionEstimateParams;
  static const FieldTable<P> t = {
      {"enabled", &P::enabled, "", {}, "the MPC's mu follows the slips the feet feel (false: always mpc.mu)"},
      {"min_mu", &P::min_mu, "", closed(0.05, 2), "the estimate never goes below this; a slip that implies less is ignored (a foot off an edge)"},
      {"slip_speed_mps", &P::slip_speed_mps, "m/s", closed(0.01, 5), "horizontal stance-foot speed that counts as sliding"},
      {"slip_time_s", &P::slip_time_s, "s", closed(0.001, 1), "... for this long in a row (one slip per this much sliding)"},
      {"min_load_fraction", &P::min_load_fraction, "", closed(0, 1),
       "a foot is judged only while the MPC has it carry this fraction of the weight (a barely loaded foot drags)"},
      {"settle_s", &P::settle_s, "s", closed(0, 1), "not within this of a touch-down (the foot is still stopping) or of a scheduled lift-off (it drags)"},
      {"margin", &P::margin, "", closed(0.1, 1), "after a slip the pyramid holds this fraction of the force ratio that slipped, in the direction the foot pushed"},
      {"max_step", &P::max_step, "", closed(0, 1), "one slip lowers the estimate by at most this fraction of it"},
      {"recovery_per_s", &P::recovery_per_s, "1/s", closed(0, 10), "rise of the estimate towards mpc.mu per second without slips"},
  };
  return t;
}

const FieldTable<OrientationFilterParams>& orientation_fields() {
  using P = OrientationFilterParams;
  static const FieldTable<P> t = {
      {"correction_gain_per_s", &P::correction_gain_per_s, "1/s", above(0), "k_p: pull of the IMU quaternion"},
      {"bias_gain_per_s2", &P::bias_gain_per_s2, "1/s^2", above(0), "k_i: integral gain of the gyro-bias estimate"},
      {"max_gyro_bias_radps", &P::max_gyro_bias_radps, "rad/s", above(0), "clamp of the bias estimate (per axis)"},
  };
  return t;
}

const FieldTable<KalmanFilterParams>& kalman_fields() {
  using P = KalmanFilterParams;
  static const FieldTable<P> t = {
      {"accel_noise_mps2_per_sqrt_hz", &P::accel_noise_mps2_per_sqrt_hz, "m/s^2/sqrt(Hz)", above(0),
       "velocity random walk from the accelerometer input"},
      {"position_noise_m_per_sqrt_hz", &P::position_noise_m_per_sqrt_hz, "m/sqrt(Hz)", above(0), "position model error"},
      {"foot_noise_m_per_sqrt_hz", &P::foot_noise_m_per_sqrt_hz, "m/sqrt(Hz)", above(0), "a trusted stance foot creeping"},
      {"untrusted_foot_noise_m_per_sqrt_hz", &P::untrusted_foot_noise_m_per_sqrt_hz, "m/sqrt(Hz)", above(0),
       "a swing foot: free to move"},
      {"kinematic_position_noise_m", &P::kinematic_position_noise_m, "m", above(0),
       "foot position relative to the trunk, one sample"},
      {"kinematic_velocity_noise_mps", &P::kinematic_velocity_noise_mps, "m/s", above(0),
       "trunk velocity from one stance leg, one sample"},
      {"untrusted_variance_scale", &P::untrusted_variance_scale, "", above(0), "variance multiplier at zero trust"},
      {"touchdown_ramp_s", &P::touchdown_ramp_s, "s", above(0), "trust rises from 0 to 1 over this after touch-down"},
      {"vertical_settle_s", &P::vertical_settle_s, "s", above(0), "z trust rises over this"},
      {"liftoff_ramp_s", &P::liftoff_ramp_s, "s", above(0), "trust falls to 0 over this before lift-off"},
      {"foothold_height_noise_m", &P::foothold_height_noise_m, "m", above(0),
       "ground prior per sample: a settled foot is where the ground is predicted"},
      {"foothold_step_gate_m", &P::foothold_step_gate_m, "m", above(0),
       "no prior for a stance this far off the predicted height"},
      {"foothold_plane_tolerance_m", &P::foothold_plane_tolerance_m, "m", above(0),
       "footholds within this of their best-fit plane lie on a plane"},
      {"slip_velocity_mps", &P::slip_velocity_mps, "m/s", above(0), "a stance leg disagreeing by more is slipping"},
      {"initial_position_sigma_m", &P::initial_position_sigma_m, "m", above(0), "initial standard deviation of p"},
      {"initial_velocity_sigma_mps", &P::initial_velocity_sigma_mps, "m/s", above(0), "initial standard deviation of v"},
      {"dropped_input_accel_sigma_mps2", &P::dropped_input_accel_sigma_mps2, "m/s^2", above(0),
       "extra velocity noise on a tick without accelerometer"},
  };
  return t;
}

const FieldTable<StandupParams>& standup_fields() {
  using P = StandupParams;
  static const FieldTable<P> t = {
      {"duration_s", &P::duration_s, "s", above(0), "rise time from lying to the nominal stance"},
      {"kp_Nm_per_rad", &P::kp_Nm_per_rad, "N m/rad", above(0), "joint stiffness"},
      {"kd_Nms_per_rad", &P::kd_Nms_per_rad, "N m s/rad", above(0), "joint damping"},
      {"weight_feedforward", &P::weight_feedforward, "", {}, "carry a quarter of the weight per leg (J^T m g / 4)"},
  };
  return t;
}

const FieldTable<SafetySettings>& safety_fields() {
  using P = SafetySettings;
  static const FieldTable<P> t = {
      {"enabled", &P::enabled, "", {}, "wrap the controller in the safety guard"},
      {"mpc_time_budget_us", &P::mpc_time_budget_us, "us", at_least(0),
       "an MPC update slower than this is an overrun and a fault (0: overruns of the update period only counted)"},
  };
  return t;
}

const FieldTable<SafetyParams>& guard_fields() {
  using P = SafetyParams;
  static const FieldTable<P> t = {
      {"fault_persist_ticks", &P::fault_persist_ticks, "ticks", closed(1, 1e9),
       "consecutive ticks with a rejected reading before the safe damping mode"},
      {"mpc_fault_persist_updates", &P::mpc_fault_persist_updates, "", closed(1, 1e9),
       "failed or overrun MPC updates in a row before the safe damping mode"},
      {"joint_range_margin_rad", &P::joint_range_margin_rad, "rad", above(0),
       "joint readings this far past the range are rejected"},
      {"max_joint_speed_radps", &P::max_joint_speed_radps, "rad/s", above(0), "faster joint velocities are rejected"},
      {"max_gyro_radps", &P::max_gyro_radps, "rad/s", above(0), "larger gyro readings are rejected"},
      {"max_accel_mps2", &P::max_accel_mps2, "m/s^2", above(0), "larger accelerometer readings are rejected"},
      {"damping_Nms_per_rad", &P::damping_Nms_per_rad, "N m s/rad", above(0), "kd of the safe damping mode"},
  };
  return t;
}

/// The gaits but stand (the stepping gait's choices), index i + 1 of kGaitNames (literals: NUL-terminated).
std::vector<const char*> stepping_gait_names() {
  std::vector<const char*> names;
  for (int i = 1; i < kNumGaits; ++i) names.push_back(kGaitNames[i].data());
  return names;
}

const FieldTable<TransitionParams>& transition_fields() {
  using P = TransitionParams;
  static const FieldTable<P> t = {
      {"stepping_gait",
       Choice<P>{stepping_gait_names(),
                 [](P& p, std::size_t i) { p.stepping_gait = static_cast<GaitId>(i + 1); }, "gait"},
       "", {}, "a standing robot steps in this gait: a velocity command in stand, a push"},
      {"command_deadband_mps", &P::command_deadband_mps, "m/s", closed(0, 1),
       "forward and sideways commands up to this are zero (stand with a larger one steps)"},
      {"command_deadband_dps", &P::command_deadband_dps, "deg/s", closed(0, 90), "yaw rate commands up to this are zero"},
      {"decel_mps2", &P::decel_mps2, "m/s^2", closed(0.1, 20),
       "a deferred gait switch ramps the forward and sideways commands towards the gait's entry speeds this fast"},
      {"yaw_decel_dps2", &P::yaw_decel_dps2, "deg/s^2", closed(1, 5000), "... and the yaw rate command this fast"},
      {"entry_margin", &P::entry_margin, "", closed(0, 1), "... towards this fraction of the entry speeds"},
      {"speed_filter_time_s", &P::speed_filter_time_s, "s", closed(0, 2),
       "the measured speeds the entry rules compare are low-passed with this time constant"},
      {"settle_time_s", &P::settle_time_s, "s", closed(0, 10),
       "stand is entered after the speeds have been within its entry speeds this long (and the command zero)"},
      {"push_recovery", &P::push_recovery, "", {},
       "a standing robot whose capture point leaves the support polygon steps (the stepping gait)"},
      {"capture_margin_m", &P::capture_margin_m, "m", closed(-0.5, 0.5),
       "the support polygon of the push test is shrunk by this"},
      {"envelope_clamp", &P::envelope_clamp, "", {},
       "commands stay inside the robot's operating envelope (its robot file's `envelope:`): a gait it does not list is "
       "refused, heights and speeds are clamped (off: to measure one)"},
      {"envelope_follows_friction", &P::envelope_follows_friction, "", {},
       "the envelope's speed limits shrink with the felt friction ..."},
      {"envelope_full_speed_mu", &P::envelope_full_speed_mu, "", left_open(0, 2),
       "... below this felt mu: x min(1, mu_felt / envelope_full_speed_mu)"},
  };
  return t;
}

const FieldTable<FaultInjection>& fault_fields() {
  using P = FaultInjection;
  static const FieldTable<P> t = {
      {"infeasible_qp_first_update", &P::infeasible_qp_first_update, "", at_least(0),
       "from this MPC update on (0-based) ..."},
      {"infeasible_qp_updates", &P::infeasible_qp_updates, "", at_least(0),
       "... this many updates get an infeasible QP (0: none)"},
  };
  return t;
}

const FieldTable<GaitParams>& gait_fields() {
  using P = GaitParams;
  static const FieldTable<P> t = {
      {"period_s", &P::period_s, "s", above(0), "cycle period"},
      {"horizon_steps", &P::horizon_steps, "", closed(1, kMaxHorizon),
       "MPC steps over one cycle (the step, period_s / horizon_steps, within [0.01, 0.1] s)"},
      {"offsets", &P::offsets, "", half_open(0, 1), "per leg [FR, FL, HR, HL]: touch-down phase, fraction of the cycle"},
      {"stance_fractions", &P::stance_fractions, "", closed(0, 1),
       "per leg: fraction of the cycle in stance (0: held up, 1: always down)"},
      {"entry_max_vx_mps", &P::entry_max_vx_mps, "m/s", closed(0, 20),
       "the gait is entered at a measured |forward speed| up to this (the transition guard brings it there first)"},
      {"entry_max_vy_mps", &P::entry_max_vy_mps, "m/s", closed(0, 20), "... and |sideways speed| up to this"},
      {"entry_max_yaw_rate_dps", &P::entry_max_yaw_rate_dps, "deg/s", closed(0, 2000),
       "... and |yaw rate| up to this"},
      {"max_tilt_deg", &P::max_tilt_deg, "deg", closed(0, 90),
       "the steepest felt ground (the stance plane's tilt) the gait is commanded on; steeper, the guard keeps the running gait if it may, else the stepping gait"},
      {"max_accel_mps2", &P::max_accel_mps2, "m/s^2", closed(0.1, 100),
       "rate limit of the forward and sideways commands while the gait runs (locomotion.max_accel_mps2 when lower)"},
  };
  return t;
}

template <class... Keys>
std::vector<std::string> joined(const Keys&... lists) {
  std::vector<std::string> out;
  (out.insert(out.end(), lists.begin(), lists.end()), ...);
  return out;
}

/// Reads the section `key` of root with one table (every key required, no other key).
template <class S>
void read_section(const YamlMap& root, const std::string& key, const FieldTable<S>& table, S& out) {
  const YamlMap m = root.map(key);
  m.check_keys(keys_of(table));
  read_fields(m, table, out);
}

MpcParams read_mpc(const YamlMap& root, MpcModelSettings& model) {
  const YamlMap m = root.map("mpc");
  m.check_keys(joined(keys_of(mpc_model_fields()), keys_of(mpc_fields())));
  MpcParams p;
  read_fields(m, mpc_model_fields(), model);
  read_fields(m, mpc_fields(), p);
  if (model.f_max_N && *model.f_max_N < p.f_min_N)
    m.fail("f_max_N", "expected a number >= f_min_N (" + number_text(p.f_min_N) + ")");
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    throw YamlError(m.file(), m.path(), e.what(), yaml_line(m.node()));
  }
  return p;
}

LegControlParams read_leg_control(const YamlMap& root) {
  LegControlParams p;
  read_section(root, "leg_control", leg_fields(), p);
  const YamlMap m = root.map("leg_control");
  if (p.swing_shape_full_height_m <= p.default_swing_height_m)
    m.fail("swing_shape_full_height_m", "expected a height above default_swing_height_m");
  if (p.swing_xy_end_phase - p.swing_xy_start_phase < 0.2)
    m.fail("swing_xy_end_phase", "expected at least 0.2 after swing_xy_start_phase");
  return p;
}

EstimatorParams read_estimator(const YamlMap& root) {
  const YamlMap m = root.map("estimator");
  m.check_keys({"orientation", "kalman"});
  EstimatorParams p;
  read_section(m, "orientation", orientation_fields(), p.orientation);
  read_section(m, "kalman", kalman_fields(), p.kalman);
  return p;
}

SafetySettings read_safety(const YamlMap& root) {
  const YamlMap m = root.map("safety");
  m.check_keys(joined(keys_of(safety_fields()), keys_of(guard_fields())));
  SafetySettings s;
  read_fields(m, safety_fields(), s);
  read_fields(m, guard_fields(), s.guard);
  return s;
}

LocomotionParams read_locomotion(const YamlMap& root) {
  const YamlMap m = root.map("locomotion");
  m.check_keys(joined(keys_of(locomotion_fields()), keys_of(command_filter_fields())));
  LocomotionParams p;
  read_fields(m, locomotion_fields(), p);
  read_fields(m, command_filter_fields(), p.command_filter);
  return p;
}

ControllerConfig read_controller_file(const YamlMap& root) {
  root.check_keys({"mpc", "leg_control", "footholds", "contact", "locomotion", "ground_plane", "friction", "estimator",
                   "standup", "safety", "transitions", "faults"});
  ControllerConfig c;
  c.mpc = read_mpc(root, c.mpc_model);
  c.leg = read_leg_control(root);
  read_section(root, "footholds", foothold_fields(), c.footholds);
  read_section(root, "contact", contact_fields(), c.contact);
  c.locomotion = read_locomotion(root);
  read_section(root, "ground_plane", ground_plane_fields(), c.ground_plane);
  if (c.ground_plane.tilt_leave_deg > c.ground_plane.tilt_enter_deg)
    root.map("ground_plane").fail("tilt_leave_deg", "expected a tilt <= tilt_enter_deg (" +
                                                        number_text(c.ground_plane.tilt_enter_deg) + ")");
  read_section(root, "friction", friction_fields(), c.friction);
  c.estimator = read_estimator(root);
  read_section(root, "standup", standup_fields(), c.standup);
  c.safety = read_safety(root);
  read_section(root, "transitions", transition_fields(), c.transitions);
  read_section(root, "faults", fault_fields(), c.faults);
  return c;
}

GaitTable read_gaits(const YamlMap& root) {
  root.check_keys({"gaits"});
  const YamlMap gaits = root.map("gaits");
  std::vector<std::string> names(kGaitNames.begin(), kGaitNames.end());
  gaits.check_keys(names);
  GaitTable table;
  for (int i = 0; i < kNumGaits; ++i) {
    GaitParams& g = table[i];
    g.id = static_cast<GaitId>(i);
    read_section(gaits, names[i], gait_fields(), g);
    if (g.mpc_dt_s() < 0.01 || g.mpc_dt_s() > 0.1)
      gaits.map(names[i]).fail("horizon_steps", "expected period_s / horizon_steps within [0.01, 0.1] s");
  }
  return table;
}

bool on_path(const std::string& inner, const std::string& outer) {
  return inner.size() > outer.size() && inner.compare(0, outer.size(), outer) == 0 &&
         (inner[outer.size()] == '.' || inner[outer.size()] == '[');
}

}  // namespace

std::optional<std::string> override_for_field(const std::string& field,
                                              const std::map<std::string, std::string>& overrides) {
  for (const auto& kv : overrides)
    if (kv.first == field || on_path(field, kv.first)) return kv.first;
  for (const auto& kv : overrides)
    if (on_path(kv.first, field)) return kv.first;
  return std::nullopt;
}

std::vector<FieldDoc> controller_field_docs() {
  std::vector<FieldDoc> d;
  document_fields(mpc_model_fields(), "mpc", d);
  document_fields(mpc_fields(), "mpc", d);
  document_fields(leg_fields(), "leg_control", d);
  document_fields(foothold_fields(), "footholds", d);
  document_fields(contact_fields(), "contact", d);
  document_fields(locomotion_fields(), "locomotion", d);
  document_fields(command_filter_fields(), "locomotion", d);
  document_fields(ground_plane_fields(), "ground_plane", d);
  document_fields(friction_fields(), "friction", d);
  document_fields(orientation_fields(), "estimator.orientation", d);
  document_fields(kalman_fields(), "estimator.kalman", d);
  document_fields(standup_fields(), "standup", d);
  document_fields(safety_fields(), "safety", d);
  document_fields(guard_fields(), "safety", d);
  document_fields(transition_fields(), "transitions", d);
  document_fields(fault_fields(), "faults", d);
  return d;
}

std::vector<FieldDoc> gait_field_docs() {
  std::vector<FieldDoc> d;
  document_fields(gait_fields(), "gaits.<name>", d);
  return d;
}

std::vector<std::string> differing_fields(const ControllerConfig& a, const ControllerConfig& b) {
  std::vector<std::string> out;
  auto add = [&out](const std::string& prefix, const std::vector<std::string>& keys) {
    for (const std::string& k : keys) out.push_back(prefix + "." + k);
  };
  add("mpc", differing_fields(mpc_model_fields(), a.mpc_model, b.mpc_model));
  add("mpc", differing_fields(mpc_fields(), a.mpc, b.mpc));
  add("leg_control", differing_fields(leg_fields(), a.leg, b.leg));
  add("footholds", differing_fields(foothold_fields(), a.footholds, b.footholds));
  add("contact", differing_fields(contact_fields(), a.contact, b.contact));
  add("locomotion", differing_fields(locomotion_fields(), a.locomotion, b.locomotion));
  add("locomotion", differing_fields(command_filter_fields(), a.locomotion.command_filter, b.locomotion.command_filter));
  add("ground_plane", differing_fields(ground_plane_fields(), a.ground_plane, b.ground_plane));
  add("friction", differing_fields(friction_fields(), a.friction, b.friction));
  add("estimator.orientation", differing_fields(orientation_fields(), a.estimator.orientation, b.estimator.orientation));
  add("estimator.kalman", differing_fields(kalman_fields(), a.estimator.kalman, b.estimator.kalman));
  add("standup", differing_fields(standup_fields(), a.standup, b.standup));
  add("safety", differing_fields(safety_fields(), a.safety, b.safety));
  add("safety", differing_fields(guard_fields(), a.safety.guard, b.safety.guard));
  add("transitions", differing_fields(transition_fields(), a.transitions, b.transitions));
  add("faults", differing_fields(fault_fields(), a.faults, b.faults));
  return out;
}

std::vector<std::string> differing_fields(const GaitParams& a, const GaitParams& b) {
  return differing_fields(gait_fields(), a, b);
}

}  // namespace config

namespace {

/// controller.yaml with each layer of overrides set onto its tree in turn (a later layer wins),
/// read through the tables, and gaits.yaml.
ControllerConfig read_with_layers(const std::string& config_dir,
                                  std::initializer_list<const std::map<std::string, std::string>*> layers) {
  const std::string path = config_dir + "/controller.yaml";
  ControllerConfig c;
  try {
    YAML::Node doc = load_yaml_file(path);
    if (!doc.IsMap()) throw YamlError(path, "", "expected a mapping of controller sections at the top level");
    for (const auto* layer : layers)
      for (const auto& [key, value] : *layer) apply_dotted_override(doc, path, key, value);
    c = config::read_controller_file(YamlMap(doc, path, ""));
  } catch (const YAML::Exception& e) {
    throw yaml_error_from(e, path);  // a reader that missed a check: still bad input, in this file
  }
  c.gaits = load_gait_table(config_dir + "/gaits.yaml");
  return c;
}

}  // namespace

ControllerConfig load_controller_config(const std::string& config_dir,
                                        const std::map<std::string, std::string>& overrides) {
  return read_with_layers(config_dir, {&overrides});
}

ControllerConfig load_controller_config(const std::string& config_dir, const RobotModel& robot,
                                        const std::map<std::string, std::string>& overrides) {
  ControllerConfig c;
  try {
    c = read_with_layers(config_dir, {&robot.controller_settings, &overrides});
  } catch (const YamlError& e) {
    // an error under one of the robot file's settings (and not the scenario's) is the robot file's
    if (config::override_for_field(e.field(), overrides)) throw;
    const std::optional<std::string> key = config::override_for_field(e.field(), robot.controller_settings);
    if (!key) throw;
    throw YamlError(robot.source_path, "controller." + *key,
                    e.field() == *key ? e.problem() : "field `" + e.field() + "`: " + e.problem());
  }
  resolve_mpc_model(robot, c);
  scale_gait_timing(robot, c);
  if (!robot.envelope_file.empty()) {
    if (!std::ifstream(robot.envelope_file))
      throw YamlError(robot.source_path, "envelope",
                      "expected an envelope file (relative to the robot file's folder); there is none at " +
                          robot.envelope_file + " (measure one with tools/envelope.py, or remove the key)");
    c.envelope = load_envelope(robot.envelope_file, robot.name);
  }
  for (const GaitParams& g : c.gaits)
    if (g.mpc_dt_s() < 0.01 || g.mpc_dt_s() > 0.1)
      throw YamlError(robot.source_path, "nominal_stance.body_height_m",
                      "gait `" + std::string(gait_name(g.id)) + "` scaled to this height has an MPC step of " +
                          config::number_text(g.mpc_dt_s()) + " s, outside [0.01, 0.1] s");
  if (c.mpc.f_max_N < c.mpc.f_min_N)
    throw YamlError(robot.source_path, "controller.mpc.f_max_N",
                    "the legs hold only " + config::number_text(c.mpc.f_max_N) +
                        " N at the nominal stance (joint torque limits), below mpc.f_min_N (" +
                        config::number_text(c.mpc.f_min_N) + " N): set mpc.f_max_N in the robot file's controller section");
  return c;
}

GaitTable load_gait_table(const std::string& path) {
  try {
    return config::read_gaits(YamlMap(load_yaml_file(path), path, ""));
  } catch (const YAML::Exception& e) {
    throw yaml_error_from(e, path);
  }
}

}  // namespace cmpc
