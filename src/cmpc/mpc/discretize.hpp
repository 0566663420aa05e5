#pragma once
// Zero-order-hold discretisation of Sec. IV-C, eqs. (25)-(26).
#include "cmpc/mpc/srbd_model.hpp"

namespace cmpc {

/// Eq. (25): the state transition of the extended system [x; u]' = [A B; 0 0][x; u] over dt,
/// giving x[n+1] = A_d x[n] + B_d u[n] (eq. 26). For the SRBD model A_c^3 = 0 and A_c^2 B_c = 0,
/// but the series is evaluated to the A^2 term for both outputs, which is exact whenever the
/// extended matrix M satisfies M^3 = 0 (checked in tests against a general matrix exponential):
///   A_d = I + A dt + A^2 dt^2 / 2,   B_d = (I dt + A dt^2 / 2 + A^2 dt^3 / 6) B.
/// Precondition: A is nilpotent of order 3 (true for srbd_A_continuous); a general A needs expm.
void discretize_zoh(const StateMat& A_c, const InputMat& B_c, double dt_s, StateMat& A_d, InputMat& B_d);

/// The state part only: A_d = I + A dt + A^2 dt^2 / 2 (exact for A^3 = 0).
StateMat discretize_state_matrix(const StateMat& A_c, double dt_s);

/// The input part only, given A_c: B_d = (I dt + A dt^2/2 + A^2 dt^3/6) B (exact for M^3 = 0).
/// `input_integrator` is (I dt + A dt^2/2 + A^2 dt^3/6), shared by every step with the same A.
StateMat input_integrator(const StateMat& A_c, double dt_s);

}  // namespace cmpc
