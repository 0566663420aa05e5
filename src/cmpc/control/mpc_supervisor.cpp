#include "cmpc/control/mpc_supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cmpc {

MpcSupervisor::MpcSupervisor(double mpc_update_period_s) : update_period_s_(mpc_update_period_s) {
  if (!(std::isfinite(mpc_update_period_s) && mpc_update_period_s > 0.0))
    throw std::invalid_argument("MpcSupervisor: the MPC update period must be a positive number of seconds");
}

const MpcOutput& MpcSupervisor::update(ConvexMpc& mpc, const MpcInput& input, int steps, double dt_s,
                                       std::array<Vec3, kNumLegs>& f_cmd_world_N) {
  if (infeasible_first_update_ >= 0 && updates_ >= infeasible_first_update_ &&
      updates_ - infeasible_first_update_ < infeasible_updates_)
    mpc.make_next_qp_infeasible();
  ++updates_;
  const MpcOutput& out = mpc.update(input);
  review(out, steps, dt_s, f_cmd_world_N);
  return out;
}

void MpcSupervisor::review(const MpcOutput& out, int steps, double dt_s, std::array<Vec3, kNumLegs>& f_cmd_world_N) {
  const bool solved = out.info.status == MpcStatus::kOk || out.info.status == MpcStatus::kNoStanceFeet;
  const double budget_us = time_budget_us_ > 0.0 ? time_budget_us_ : update_period_s_ * 1e6;
  const bool overrun = out.info.total_us > budget_us;
  status_ = out.info.status;
  qp_status_ = out.info.qp_status;
  qp_failures_ += solved ? 0 : 1;
  overruns_ += overrun ? 1 : 0;
  fault_ = !solved || (overrun && time_budget_us_ > 0.0);
  if (!fault_) {
    last_good_ = &out;
    f_cmd_world_N = out.f_world_N;
    plan_forces_world_N_ = out.forces_world_N;
    plan_steps_ = steps;
    plan_dt_s_ = dt_s;
    time_since_plan_s_ = 0.0;
    consecutive_faults_ = 0;
  } else {
    ++consecutive_faults_;
    follow_previous_plan(f_cmd_world_N);
  }
}

void MpcSupervisor::follow_previous_plan(std::array<Vec3, kNumLegs>& f_cmd_world_N) const {
  if (plan_steps_ == 0) return;  // no plan yet: the previous forces stay
  const int step = std::min(plan_steps_ - 1, static_cast<int>(time_since_plan_s_ / plan_dt_s_));
  f_cmd_world_N = plan_forces_world_N_[step];
}

void MpcSupervisor::report(ControllerTelemetry& t) const {
  t.mpc_status = status_;
  t.mpc_qp_status = qp_status_;
  t.mpc_fault = fault_;
  t.mpc_consecutive_faults = consecutive_faults_;
  t.mpc_overruns = overruns_;
  t.mpc_qp_failures = qp_failures_;
}

}  // namespace cmpc
