#pragma once
// The operator command at time t from a scenario's `commands` list: each entry holds until the
// next, unspecified fields persist, and with ramp_s the numeric fields the entry sets move
// linearly from their values at the entry's t_s to the new values over ramp_s seconds (fields
// it does not set carry on with any ramp in progress). Built once (allocates); at() does not.
#include <array>
#include <vector>

#include "cmpc/control/io.hpp"
#include "cmpc/scenario/scenario.hpp"

namespace cmpc::scenario {

class CommandSchedule {
 public:
  /// `initial` holds before the first entry (gait stand, zero velocities, nominal height).
  CommandSchedule(const std::vector<CommandEntry>& entries, const OperatorCommand& initial);
  /// The command at time t_s (yaw rate in rad/s as OperatorCommand wants it).
  OperatorCommand at(double t_s) const;

 private:
  static constexpr int kFields = 6;  // vx, vy, yaw rate, body height, swing height, stance width
  struct Ramp {
    double t_s, ramp_s, from, to;
  };
  double field_at(int k, double t_s) const;
  std::array<double, kFields> initial_values_{};
  std::array<std::vector<Ramp>, kFields> ramps_;
  std::vector<std::pair<double, GaitId>> gaits_;
  GaitId initial_gait_ = GaitId::kStand;
};

}  // namespace cmpc::scenario
