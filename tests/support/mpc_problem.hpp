#pragma once
// One MPC problem as the condensing sees it, for tests that build their own (random horizons,
// stance patterns and references) and check a form of the QP against another.
#include <array>

#include "cmpc/common/contact_table.hpp"
#include "cmpc/mpc/condense.hpp"  // HorizonModel
#include "cmpc/mpc/mpc_params.hpp"
#include "support/production_config.hpp"

namespace cmpc::test {

struct MpcProblem {
  MpcParams params = production_config().mpc;  ///< the file's weights; horizon and dt_s set by the test
  HorizonModel model;
  ContactTable contacts{};
  StateVec x0;
  std::array<StateVec, kMaxHorizon> x_ref{};
};

}  // namespace cmpc::test
