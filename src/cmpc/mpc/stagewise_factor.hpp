#pragma once
// A stage-wise factor of the condensed Hessian H of condense.hpp (eq. 31), from a Riccati
// recursion over the horizon: O(k) fixed-size blocks, H never formed. It serves the least-
// distance solver through the HessianFactor interface (src/cmpc/qp/hessian_factor.hpp).
//
// With Q = 2 L (the state weights), R = 2 alpha I and x_0 = 0 (H does not depend on x0), the
// quadratic form is a sum over the steps i = 0..k-1 of the states X[i] = x_{i+1} the forces U
// produce:
//   0.5 U'HU = sum_i 0.5 x_{i+1}'Q x_{i+1} + 0.5 u_i'R u_i,    x_{i+1} = A x_i + B_i u_i     (27)-(31)
// (B_i: the stance columns of B_d[i], u_i: step i's stance forces). The backward Riccati
// recursion, P_{k} = Q (the value matrix of the last state),
//   Y_i = P_{i+1} B_i,   D_i = R + B_i'Y_i = L_i L_i' (Cholesky, 3 f_i x 3 f_i),
//   Z_i = Y_i L_i^-T,    P_i = Q + A'(P_{i+1} - Z_i Z_i') A                                  (R1)-(R3)
// completes the squares step by step (dynamic programming):
//   0.5 U'HU = sum_i 0.5 |w_i|^2,   w_i = L_i'u_i + Z_i'A x_i                                (R4)
// So w = F'U with F' block lower triangular, H = F F', and F (upper triangular in U's order)
// is the factor L of the least-distance coordinates u = L'(U - x0). Its products are one sweep:
//   L^-T w (U from w, forward):  u_i = L_i^-T (w_i - Z_i'A x_i),  x_{i+1} = A x_i + B_i u_i     (S1)
//   L^-1 a (the transpose of S1, backward from the last nonzero step j; lambda_{j+1} = 0):
//     t_i = L_i^-1 (a_i + B_i'lambda_{i+1}),  y_i = t_i,  lambda_i = A'(lambda_{i+1} - Z_i t_i)  (S2)
//   H x (from the data, for the residuals): X forward by (27), then
//     mu_i = Q X[i] + A'mu_{i+1},  (H x)_i = B_i'mu_i + R x_i                                  (S3)
// A constraint row of step j gives L^-1 a nonzero in steps 0..j only. Swing feet have no
// variables (f_i = 0): the step only propagates P_i = Q + A'P_{i+1}A. A is applied through its
// ~10 nonzeros off the identity (CondenseWorkspace::transition_*).
// The gravity state (the 13th) is constant and B_i has no row for it, so with x_0 = 0 it stays
// zero: H involves the first 12 states only, and every block here is 12 x 12 or 12 x 3f (the
// entries of A - I in the gravity column drop out). Per step with f stance feet: about
// 2 (12 x 12 x 3f) + 1.5 (12 (3f)^2) multiply-adds for (R1)-(R3) (Y, P - Z Z'; D, Z) and
// 2 (12 x 3f) + (3f)^2 / 2 + ~10 for a sweep.
#include <Eigen/Core>
#include <array>

#include "cmpc/mpc/condense.hpp"
#include "cmpc/qp/hessian_factor.hpp"

namespace cmpc {

class StagewiseFactor final : public HessianFactor {
 public:
  StagewiseFactor() = default;

  /// (R1)-(R3) for the problem of `layout` over `model`. Reads ws.B_compact and the transition
  /// nonzeros (prepare_condense_inputs must have run for this model and layout). The factor
  /// keeps pointers to model, layout and ws: they must outlive its use and stay unchanged.
  /// False when a D_i is not numerically positive definite (the solve must not proceed).
  bool factorize(const MpcParams& params, const HorizonModel& model, const VariableLayout& layout,
                 const CondenseWorkspace& ws);

  int size() const override { return n_; }
  /// (S2): from the step of the row's last nonzero back to step 0.
  IndexRange lower_solve(Eigen::Ref<Eigen::VectorXd> v, IndexRange nonzero) override;
  /// (S1).
  void upper_solve(Eigen::Ref<Eigen::VectorXd> v) override;
  /// (S3).
  void multiply(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) override;

 private:
  static constexpr int kDyn = kStateDim - 1;  // the states H involves (all but gravity)
  using DynVec = Eigen::Matrix<double, kDyn, 1>;
  using DynMat = Eigen::Matrix<double, kDyn, kDyn>;
  using ForceMat = Eigen::Matrix<double, 3 * kNumLegs, 3 * kNumLegs>;
  using GainMat = Eigen::Matrix<double, kDyn, 3 * kNumLegs>;

  template <int F>
  bool factor_step(int i, DynMat& P);
  template <int F>
  void upper_step(int i, Eigen::Ref<Eigen::VectorXd> v, DynVec& x) const;
  template <int F>
  void lower_step(int i, Eigen::Ref<Eigen::VectorXd> v, DynVec& lambda) const;
  DynVec apply_A(const DynVec& x) const;
  DynVec apply_At(const DynVec& x) const;

  int n_ = 0, k_ = 0;
  double r_ = 0.0;           // R = 2 alpha
  DynVec q_ = DynVec::Zero();  // diagonal of Q = 2 L
  const HorizonModel* model_ = nullptr;
  const VariableLayout* layout_ = nullptr;
  const CondenseWorkspace* ws_ = nullptr;
  int nz_ = 0;                              // nonzeros of A - I among the 12 states
  std::array<int, kDyn * kDyn> a_row_{}, a_col_{};
  std::array<double, kDyn * kDyn> a_value_{};
  std::array<ForceMat, kMaxHorizon> L_{};  // L_i (lower, top-left 3 f_i)
  std::array<GainMat, kMaxHorizon> Z_{};   // Z_i (left 3 f_i columns)
  std::array<int, 3 * kNumLegs * kMaxHorizon> step_of_column_{};
  std::array<DynVec, kMaxHorizon> states_{};  // (S3)'s forward states
};

}  // namespace cmpc
