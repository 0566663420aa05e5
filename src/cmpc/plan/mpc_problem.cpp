#include "cmpc/plan/mpc_problem.hpp"

#include <cmath>

#include "cmpc/math/rotation.hpp"

namespace cmpc {

void plan_footholds(const GaitParams& gait, const FootholdParams& params, const FootholdRequest& request,
                    std::array<Vec3, kNumLegs>& footholds) {
  const BodyState& body = request.body;
  const BodyMotionCommand& command = request.command;
  const double phase = request.phase, ground_z_m = request.ground_z_m;
  const double yaw = body.rpy_rad.z();
  const Vec3 v_cmd_world = heading_to_world(command.v_heading_mps, yaw);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegPhase lp = leg_phase(gait, leg, phase);
    const double t_td = lp.stance ? lp.time_left_s + gait.swing_duration_s(leg) : lp.time_left_s;
    const Vec3 nominal(request.nominal_feet_body_m[leg].x(), request.nominal_feet_body_m[leg].y(), 0.0);
    FootholdInput in;
    in.p_hip_world_at_touchdown_m =
        body.p_world_m + v_cmd_world * t_td + rot_z(yaw + command.yaw_rate_radps * t_td) * nominal;
    in.v_com_world_mps = body.v_world_mps;
    in.v_cmd_world_mps = v_cmd_world;
    in.yaw_rate_cmd_radps = command.yaw_rate_radps;
    in.stance_duration_s = gait.stance_duration_s(leg);
    in.body_height_m = request.body_height_m;
    in.gravity_mps2 = request.gravity_mps2;
    in.ground_z_m = ground_z_m;
    footholds[leg] = foothold(params, in);
    const Vec3 rel = footholds[leg] - body.p_world_m;
    const double dx_heading = std::cos(yaw) * rel.x() + std::sin(yaw) * rel.y();
    footholds[leg].z() = ground_z_m + request.ground_slope * dx_heading;
    if (request.ground_slope_cross != 0.0)
      footholds[leg].z() += request.ground_slope_cross * (-std::sin(yaw) * rel.x() + std::cos(yaw) * rel.y());
  }
}

void build_mpc_input(const GaitParams& gait, double phase, int horizon, double dt_s, double gravity_mps2,
                     const PlanState& plan, MpcInput& in) {
  const BodyState& s = plan.body;
  const Vec3 p_now = plan.measured_p_world_m.allFinite() ? plan.measured_p_world_m : s.p_world_m;
  in.x0 = make_srbd_state(s.rpy_rad, p_now, s.omega_world_radps, s.v_world_mps, gravity_mps2);
  reference_trajectory(s, plan.command, horizon, dt_s, gravity_mps2, in.x_ref);
  contact_table(gait, phase, horizon, dt_s, in.contacts);
  ballistic_flight_reference(gait, phase, horizon, dt_s, gravity_mps2, in.x_ref);
  in.contacts[0] = plan.contact_now;
  Vec3 reference_offset = p_now - s.p_world_m;
  reference_offset.z() = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    bool planted = plan.contact_now[leg];
    for (int n = 0; n < horizon; ++n) {
      planted = planted && in.contacts[n][leg];
      // The COM along the reference, shifted to start at the measured position (the reference
      // may start at an integrated target instead).
      const Vec3 p_com = (n == 0) ? p_now : Vec3(in.x_ref[n - 1].segment<3>(kPos) + reference_offset);
      const Vec3& p_foot = planted ? plan.p_foot_world_m[leg] : plan.foothold_world_m[leg];
      in.r_world_m[n][leg] = p_foot - (p_com + plan.com_offset_world_m);
    }
  }
}

}  // namespace cmpc

namespace cmpc {

namespace {

bool all_in_flight(const GaitParams& gait, double phase) {
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (leg_in_stance(gait, leg, phase)) return false;
  return true;
}

}  // namespace

void ballistic_flight_reference(const GaitParams& gait, double phase, int horizon, double dt_s, double gravity_mps2,
                                std::array<StateVec, kMaxHorizon>& x_ref) {
  // Sample the schedule finely (1 ms) from one cycle before now to two after, to find each
  // flight's take-off and landing times relative to now.
  const double step_s = 0.001;
  const double horizon_s = horizon * dt_s;
  double t = -gait.period_s;
  auto flying = [&](double time) { return all_in_flight(gait, phase + time / gait.period_s); };
  bool prev = flying(t);
  double takeoff_s = prev ? -1e9 : 0.0;
  for (t += step_s; t <= horizon_s + gait.period_s; t += step_s) {
    const bool now = flying(t);
    if (now && !prev) takeoff_s = t;
    if (!now && prev && takeoff_s > -1e8) {
      const double landing_s = t, duration = landing_s - takeoff_s;
      if (takeoff_s > horizon_s) break;
      for (int i = 0; i < horizon; ++i) {
        const double ti = (i + 1) * dt_s;
        StateVec& x = x_ref[i];
        const double z_nom = x[kPos + 2];
        if (ti > takeoff_s && ti < landing_s) {
          const double tau = ti - takeoff_s;
          x[kPos + 2] = z_nom + 0.5 * gravity_mps2 * tau * (duration - tau);
          x[kVel + 2] = gravity_mps2 * (0.5 * duration - tau);
        } else if (ti <= takeoff_s && ti > takeoff_s - dt_s) {
          x[kVel + 2] = 0.5 * gravity_mps2 * duration;  // the take-off speed
        }
      }
    }
    prev = now;
  }
}

}  // namespace cmpc
