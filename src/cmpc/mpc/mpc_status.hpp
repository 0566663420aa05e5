#pragma once
// The outcome of one convex-MPC update (src/cmpc/mpc/convex_mpc.hpp), in a header of its own so
// that the controller's telemetry carries it without including the MPC. The values are stable:
// the scenario log (log.csv, column mpc_status) writes them as integers.
namespace cmpc {

/// Outcome of an MPC update.
enum class MpcStatus : int {
  kOk = 0,            ///< QP solved to optimality; forces valid
  kNoStanceFeet = 1,  ///< no foot in stance at any step: nothing to optimise, forces zero
  kQpFailed = 2,      ///< the QP solver did not return an optimum (see qp_status); forces zero
  kInvalidInput = 3,  ///< non-finite state, reference or foot position, or bad horizon; forces zero
};

/// Lower-case name of a status ("ok", "no_stance_feet", "qp_failed", "invalid_input").
const char* mpc_status_name(MpcStatus status);

}  // namespace cmpc
