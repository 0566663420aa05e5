#pragma once
// The contact table over the MPC horizon (Sec. IV-C, V): which feet are in stance at each step.
// The gait scheduler writes it (src/cmpc/gait/gait_schedule.hpp), the planner overwrites step 0
// with the feet down now (src/cmpc/plan/mpc_problem.hpp), and the MPC condenses its QP over the
// stance feet only (src/cmpc/mpc/condense.hpp, eq. 21 by elimination). On the ground floor
// (src/cmpc/common), so the scheduler does not depend on the MPC or its QP solvers.
#include <array>

#include "cmpc/math/types.hpp"

namespace cmpc {

inline constexpr int kMaxHorizon = 32;  ///< capacity of every per-step array (MPC steps)

/// contacts[n][leg]: foot `leg` is in stance during step n (rows beyond the horizon are unused).
using ContactTable = std::array<std::array<bool, kNumLegs>, kMaxHorizon>;

}  // namespace cmpc
