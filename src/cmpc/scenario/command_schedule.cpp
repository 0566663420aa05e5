#include "cmpc/scenario/command_schedule.hpp"
#include "cmpc/math/units.hpp"

#include <algorithm>
#include <optional>

namespace cmpc::scenario {

namespace {
}

CommandSchedule::CommandSchedule(const std::vector<CommandEntry>& entries, const OperatorCommand& initial) {
  initial_values_ = {initial.vx_mps,        initial.vy_mps,         initial.yaw_rate_radps,
                     initial.body_height_m, initial.swing_height_m, initial.stance_width_m};
  initial_gait_ = initial.gait;
  for (const CommandEntry& e : entries) {
    const std::array<std::optional<double>, kFields> values = {
        e.vx_mps,        e.vy_mps,         e.yaw_rate_dps ? std::optional<double>(*e.yaw_rate_dps * kDegToRad) : std::nullopt,
        e.body_height_m, e.swing_height_m, e.stance_width_m};
    for (int k = 0; k < kFields; ++k)
      if (values[k]) ramps_[k].push_back(Ramp{e.t_s, e.ramp_s, field_at(k, e.t_s), *values[k]});
    if (e.gait) gaits_.emplace_back(e.t_s, *e.gait);
  }
}

double CommandSchedule::field_at(int k, double t_s) const {
  const Ramp* active = nullptr;
  for (const Ramp& r : ramps_[k])
    if (r.t_s <= t_s) active = &r;
  if (active == nullptr) return initial_values_[k];
  if (active->ramp_s <= 0.0) return active->to;
  const double s = std::clamp((t_s - active->t_s) / active->ramp_s, 0.0, 1.0);
  return active->from + s * (active->to - active->from);
}

OperatorCommand CommandSchedule::at(double t_s) const {
  OperatorCommand c;
  c.gait = initial_gait_;
  for (const auto& [t, g] : gaits_)
    if (t <= t_s) c.gait = g;
  c.vx_mps = field_at(0, t_s);
  c.vy_mps = field_at(1, t_s);
  c.yaw_rate_radps = field_at(2, t_s);
  c.body_height_m = field_at(3, t_s);
  c.swing_height_m = field_at(4, t_s);
  c.stance_width_m = field_at(5, t_s);
  return c;
}

}  // namespace cmpc::scenario
