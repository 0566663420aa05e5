#pragma once
// The convex MPC of Sec. IV: from the current state, the reference trajectory, the contact
// table and the foot positions over the horizon to the ground reaction forces of the first step.
//
// Model/Data split (MuJoCo's mjModel/mjData, Pinocchio's Model/Data): MpcParams are fixed at
// construction, which validates them and sizes every buffer for the largest problem (all four
// feet in stance at every step). update() then never allocates, throws or does I/O.
//
// One update (mirrors the paper's pipeline):
//   srbd model (eqs. 16-17)  ->  discretise (eq. 25)  ->  condense (eqs. 27-32, 21-24), or for
//   long horizons the stage-wise Riccati factor in place of H (stagewise_factor.hpp)
//   ->  QP solve (our dual active set, warm-started from the previous working set shifted)
//   ->  forces of the first step, predicted forces and states.
#include <array>
#include <cstdint>

#include "cmpc/mpc/condense.hpp"
#include "cmpc/mpc/mpc_status.hpp"
#include "cmpc/mpc/qp_backend.hpp"
#include "cmpc/mpc/stagewise_factor.hpp"

namespace cmpc {

/// One update's input. x_ref[i] is the reference for the state after step i (i = 0..k-1);
/// r_world_m[i][leg] is foot `leg`'s position relative to the COM during step i, world frame
/// (r_world_m[0] from the current state, later steps from the footholds and the reference).
struct MpcInput {
  StateVec x0 = StateVec::Zero();
  std::array<StateVec, kMaxHorizon> x_ref{};
  ContactTable contacts{};
  std::array<std::array<Vec3, kNumLegs>, kMaxHorizon> r_world_m{};
  /// Steps elapsed since the previous update, for the warm start's shift (usually 1).
  int warm_start_shift_steps = 1;
  /// The friction of eqs. (23)-(24) for this update as a fraction of MpcParams::mu, in (0, 1]: the
  /// controller's estimate of the ground's (estimate/friction_estimate.hpp); 1: the nominal mu.
  double friction_scale = 1.0;
  /// The ground's unit normal (world) the friction pyramid of eqs. (22)-(24) stands on: (0, 0, 1)
  /// is the paper's level ground; on a felt slope the pyramid leans with the plane
  /// (force_constraints). Its z must be at least 0.5 (a slope up to 60 deg).
  Vec3 ground_normal_world = Vec3::UnitZ();
};

/// Builds the 13-state of eq. (17) from its parts; the gravity state is -gravity_mps2.
StateVec make_srbd_state(const Vec3& rpy_rad, const Vec3& p_world_m, const Vec3& omega_world_radps,
                         const Vec3& v_world_mps, double gravity_mps2);

struct MpcSolveInfo {
  MpcStatus status = MpcStatus::kInvalidInput;
  QpStatus qp_status = QpStatus::kInvalidInput;
  int variables = 0;
  int constraints = 0;
  int active_constraints = 0;
  int iterations = 0;
  bool stagewise = false;  ///< the update used the stage-wise form (MpcParams::structure)
  double build_us = 0.0;   ///< model, discretisation and condensing (or the stage-wise factorisation)
  double solve_us = 0.0;   ///< QP solve
  double total_us = 0.0;
  double stationarity = 0.0;
  double primal_infeasibility = 0.0;
  double objective = 0.0;
};

struct MpcOutput {
  std::array<Vec3, kNumLegs> f_world_N{};  ///< first step's forces (zero for swing feet)
  std::array<std::array<Vec3, kNumLegs>, kMaxHorizon> forces_world_N{};  ///< per step
  std::array<StateVec, kMaxHorizon> states{};  ///< predicted state after each step
  MpcSolveInfo info;
};

/// Sec. IV-C, the time-varying dynamics of the horizon: one A_d from the AVERAGE reference yaw
/// (of x_ref[0..k-1]); B_d[n] from the yaw the body has at the start of step n and that step's
/// feet r_world_m[n]: the current state's yaw for B_d[0], the reference x_ref[n-1] for n >= 1
/// (x_ref[i] is the state after step i), each discretised with the average-yaw A_c (eq. 25).
/// What ConvexMpc::update uses; a free function so that tests can check it. Allocation free.
void build_horizon_model(const MpcParams& params, const MpcInput& input, HorizonModel& model);

class ConvexMpc {
 public:
  /// Validates params (std::invalid_argument naming the parameter) and allocates everything.
  explicit ConvexMpc(const MpcParams& params);

  /// One MPC update. Never allocates or throws; on failure the output's forces are zero and
  /// info.status says why.
  const MpcOutput& update(const MpcInput& input);

  const MpcParams& params() const { return params_; }
  /// The QP of the last update (for `cmpc qp dump` and debugging). Its H is formed only by a
  /// condensed update (info.stagewise false): a stage-wise one leaves H as it was.
  const CondensedQp& last_qp() const { return qp_; }
  const Eigen::VectorXd& last_solution() const { return U_; }
  const MpcOutput& last_output() const { return out_; }
  /// Forget the previous working set (the next update starts cold).
  void reset_warm_start();
  /// Fault injection (tests, `faults.*` controller overrides): the next update that has a QP gets
  /// an infeasible one, so the solver's own infeasibility path runs: the first stance foot's
  /// normal-force row is bounded to [-2, -1] N, which its friction rows (|f_xy| <= mu f_z, so
  /// f_z >= 0) contradict. Allocation-free, like update().
  void make_next_qp_infeasible() { make_infeasible_ = true; }

 private:
  bool input_is_finite(const MpcInput& input) const;
  void build_warm_start(int shift);
  void store_working_set();
  void expand_solution();
  void clear_output(MpcStatus status);

  MpcParams params_;
  HorizonModel model_;
  CondenseWorkspace ws_;
  CondensedQp qp_;
  StagewiseFactor factor_;
  QpBackend solver_;
  Eigen::VectorXd U_;
  std::array<std::int8_t, kMaxHorizon * kNumLegs * kRowsPerFoot> warm_{};     ///< per QP row
  std::array<std::int8_t, kMaxHorizon * kNumLegs * kRowsPerFoot> previous_{}; ///< [step][leg][row]
  bool have_previous_ = false;
  bool make_infeasible_ = false;
  MpcOutput out_;
};

}  // namespace cmpc
