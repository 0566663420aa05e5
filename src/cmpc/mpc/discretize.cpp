#include "cmpc/mpc/discretize.hpp"

namespace cmpc {

StateMat discretize_state_matrix(const StateMat& A_c, double dt_s) {
  const StateMat a2 = A_c.lazyProduct(A_c);
  return StateMat::Identity() + A_c * dt_s + a2 * (0.5 * dt_s * dt_s);
}

StateMat input_integrator(const StateMat& A_c, double dt_s) {
  const StateMat a2 = A_c.lazyProduct(A_c);
  return StateMat::Identity() * dt_s + A_c * (0.5 * dt_s * dt_s) + a2 * (dt_s * dt_s * dt_s / 6.0);
}

void discretize_zoh(const StateMat& A_c, const InputMat& B_c, double dt_s, StateMat& A_d, InputMat& B_d) {
  A_d = discretize_state_matrix(A_c, dt_s);
  B_d.noalias() = input_integrator(A_c, dt_s).lazyProduct(B_c);
}

}  // namespace cmpc
