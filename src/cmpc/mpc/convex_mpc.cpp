#include "cmpc/mpc/convex_mpc.hpp"

#include <chrono>
#include <cmath>

#include "cmpc/mpc/discretize.hpp"

namespace cmpc {

namespace {

using Clock = std::chrono::steady_clock;
double elapsed_us(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

int previous_index(int step, int leg, int row) { return (step * kNumLegs + leg) * kRowsPerFoot + row; }

}  // namespace

const char* mpc_status_name(MpcStatus status) {
  switch (status) {
    case MpcStatus::kOk: return "ok";
    case MpcStatus::kNoStanceFeet: return "no_stance_feet";
    case MpcStatus::kQpFailed: return "qp_failed";
    case MpcStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

StateVec make_srbd_state(const Vec3& rpy_rad, const Vec3& p_world_m, const Vec3& omega_world_radps,
                         const Vec3& v_world_mps, double gravity_mps2) {
  StateVec x;
  x << rpy_rad, p_world_m, omega_world_radps, v_world_mps, -gravity_mps2;
  return x;
}

ConvexMpc::ConvexMpc(const MpcParams& params)
    : params_((validate(params), params)),
      qp_(params.horizon),
      solver_(params.solver, 3 * kNumLegs * params.horizon, kRowsPerFoot * kNumLegs * params.horizon,
              params.qp_max_iterations),
      U_(Eigen::VectorXd::Zero(3 * kNumLegs * params.horizon)) {
  model_.horizon = params.horizon;
}

void ConvexMpc::reset_warm_start() { have_previous_ = false; }

bool ConvexMpc::input_is_finite(const MpcInput& in) const {
  if (!in.x0.allFinite()) return false;
  for (int i = 0; i < params_.horizon; ++i) {
    if (!in.x_ref[i].allFinite()) return false;
    for (int leg = 0; leg < kNumLegs; ++leg)
      if (!in.r_world_m[i][leg].allFinite()) return false;
  }
  return true;
}

void build_horizon_model(const MpcParams& params, const MpcInput& in, HorizonModel& model) {
  // Sec. IV-C: one A from the average reference yaw; B[n] from step n's reference yaw and feet,
  // B[0] from the current state. The yaw average is taken on the unwrapped reference.
  const int k = params.horizon;
  model.horizon = k;
  double yaw_sum = 0.0;
  for (int i = 0; i < k; ++i) yaw_sum += in.x_ref[i][kTheta + 2];
  const double yaw_avg = yaw_sum / k;
  const StateMat a_c = srbd_A_continuous(yaw_avg);
  model.A_d = discretize_state_matrix(a_c, params.dt_s);
  const StateMat integrator = input_integrator(a_c, params.dt_s);
  for (int n = 0; n < k; ++n) {
    const double yaw = (n == 0) ? in.x0[kTheta + 2] : in.x_ref[n - 1][kTheta + 2];
    const InputMat b_c = srbd_B_continuous(params.body, yaw, in.r_world_m[n]);
    // B_c's nonzero rows are omega_dot and pddot (eq. 16): 13 x 6 times 6 x 12
    model.B_d[n].noalias() = integrator.middleCols<6>(kOmega).lazyProduct(b_c.middleRows<6>(kOmega));
  }
}

void ConvexMpc::build_warm_start(int shift) {
  // The previous working set, shifted: row r of leg `leg` at step n takes the side it had at
  // step n + shift of the previous solve (the last step repeats past the end).
  const VariableLayout& layout = qp_.layout;
  for (int n = 0; n < params_.horizon; ++n) {
    const int src = std::min(n + shift, params_.horizon - 1);
    for (int s = 0; s < layout.num_feet[n]; ++s) {
      const int leg = layout.leg[n][s];
      for (int r = 0; r < kRowsPerFoot; ++r)
        warm_[(layout.offset[n] / 3 + s) * kRowsPerFoot + r] = previous_[previous_index(src, leg, r)];
    }
  }
}

void ConvexMpc::store_working_set() {
  const VariableLayout& layout = qp_.layout;
  const std::span<const std::int8_t> ws = solver_.working_set();
  previous_.fill(kRowInactive);
  for (int n = 0; n < params_.horizon; ++n)
    for (int s = 0; s < layout.num_feet[n]; ++s)
      for (int r = 0; r < kRowsPerFoot; ++r)
        previous_[previous_index(n, layout.leg[n][s], r)] = ws[(layout.offset[n] / 3 + s) * kRowsPerFoot + r];
  have_previous_ = true;
}

void ConvexMpc::expand_solution() {
  const VariableLayout& layout = qp_.layout;
  for (int n = 0; n < params_.horizon; ++n) {
    for (auto& f : out_.forces_world_N[n]) f.setZero();
    for (int s = 0; s < layout.num_feet[n]; ++s)
      out_.forces_world_N[n][layout.leg[n][s]] = U_.segment<3>(layout.offset[n] + 3 * s);
  }
  out_.f_world_N = out_.forces_world_N[0];
}

void ConvexMpc::clear_output(MpcStatus status) {
  out_.info.status = status;
  for (auto& f : out_.f_world_N) f.setZero();
  for (int n = 0; n < params_.horizon; ++n)
    for (auto& f : out_.forces_world_N[n]) f.setZero();
}

const MpcOutput& ConvexMpc::update(const MpcInput& in) {
  const Clock::time_point t0 = Clock::now();
  out_.info = MpcSolveInfo{};
  if (!input_is_finite(in) || in.warm_start_shift_steps < 0 || !(in.friction_scale > 0.0 && in.friction_scale <= 1.0) ||
      !(std::abs(in.ground_normal_world.norm() - 1.0) < 1e-6 && in.ground_normal_world.z() >= 0.5)) {
    clear_output(MpcStatus::kInvalidInput);
    return out_;
  }
  build_horizon_model(params_, in, model_);
  condense_layout(in.contacts, model_.horizon, qp_.layout);
  const bool stagewise = use_stagewise(params_, qp_.layout.num_variables);
  bool factored = true;
  if (stagewise) {  // H never formed: the Riccati factor stands for it
    prepare_condense_inputs(model_, qp_.layout, ws_);
    qp_.num_variables = qp_.layout.num_variables;
    if (qp_.num_variables > 0) factored = factor_.factorize(params_, model_, qp_.layout, ws_);
  } else {
    condense_hessian(params_, model_, ws_, qp_);
  }
  condense_gradient(params_, model_, in.x0, in.x_ref, ws_, qp_);
  force_constraints(params_, params_.mu * in.friction_scale, qp_, in.ground_normal_world);
  const int n = qp_.num_variables, m = qp_.num_constraints;
  out_.info.stagewise = stagewise;
  out_.info.variables = n;
  out_.info.constraints = m;
  const Clock::time_point t1 = Clock::now();
  out_.info.build_us = elapsed_us(t0, t1);
  if (n == 0) {
    predict_states(model_, qp_.layout, in.x0, U_.head(0), out_.states);
    clear_output(MpcStatus::kNoStanceFeet);
    out_.info.qp_status = QpStatus::kOptimal;
    out_.info.total_us = elapsed_us(t0, Clock::now());
    return out_;
  }
  if (make_infeasible_) {
    qp_.lb[0] = -2.0;  // row 0 is the first stance foot's f_min <= fz <= f_max (condense.cpp)
    qp_.ub[0] = -1.0;
    make_infeasible_ = false;
  }
  const bool warm = params_.warm_start && have_previous_;
  if (warm) build_warm_start(in.warm_start_shift_steps);
  const std::span<const std::int8_t> warm_rows =
      warm ? std::span<const std::int8_t>(warm_.data(), m) : std::span<const std::int8_t>();
  QpInfo qi;
  if (!factored) {
    qi.status = QpStatus::kNumericalFailure;
  } else {
    qi = stagewise ? solver_.solve(factor_, qp_, U_.head(n), warm_rows) : solver_.solve(qp_, U_.head(n), warm_rows);
  }
  const Clock::time_point t2 = Clock::now();
  out_.info.solve_us = elapsed_us(t1, t2);
  out_.info.qp_status = qi.status;
  out_.info.iterations = qi.iterations;
  out_.info.active_constraints = qi.active_constraints;
  out_.info.stationarity = qi.stationarity;
  out_.info.primal_infeasibility = qi.primal_infeasibility;
  out_.info.objective = qi.objective;
  if (qi.status != QpStatus::kOptimal) {
    have_previous_ = false;
    clear_output(MpcStatus::kQpFailed);
  } else {
    store_working_set();
    expand_solution();
    predict_states(model_, qp_.layout, in.x0, U_.head(n), out_.states);
    out_.info.status = MpcStatus::kOk;
  }
  out_.info.total_us = elapsed_us(t0, Clock::now());
  return out_;
}

}  // namespace cmpc
