#pragma once
// Supervision of the convex MPC's updates (src/cmpc/mpc/convex_mpc.hpp) inside the locomotion
// controller: what happens when an update fails or comes late.
//
// An update is good when its status is kOk or kNoStanceFeet and it did not overrun its time
// budget. A good update's plan (its forces over the horizon, steps of dt_s) is kept and its
// first step's forces are commanded. A failed update (any other status), or one slower than an
// explicit budget, is a fault: the controller follows the last good plan at the step the time
// since that plan has reached,
//   f_cmd = forces[min(steps - 1, floor(t_since_plan / dt_s))]        (the plan shifted in time;
// its last step repeats), or keeps the previous forces when there is no good plan yet. The
// safety guard (safety.hpp) damps once mpc_fault_persist_updates faults come in a row.
//
// Time budget: set_time_budget_us() > 0 makes an update slower than the budget a fault. With no
// explicit budget (0, the default) the budget is the MPC update period, and an overrun is only
// counted: in simulation the clock waits for the solve, and acting on wall-clock time would make
// runs depend on the machine's load.
//
// Fault injection (tests, `faults.infeasible_qp_*` controller overrides): the QPs of a range of
// updates are made infeasible (ConvexMpc::make_next_qp_infeasible), so the solver's own
// infeasibility path runs.
//
// State over time, so a class. update() and review() never allocate, throw or do I/O.
#include <array>

#include "cmpc/control/io.hpp"
#include "cmpc/mpc/convex_mpc.hpp"

namespace cmpc {

class MpcSupervisor {
 public:
  /// mpc_update_period_s: the default time budget (see the header comment); must be positive.
  /// Throws std::invalid_argument otherwise.
  explicit MpcSupervisor(double mpc_update_period_s);

  /// Wall time an MPC update may take, microseconds (0: overruns of the period are only counted).
  void set_time_budget_us(double budget_us) { time_budget_us_ = budget_us; }
  /// The QPs of `count` updates, from update number `first_update` on (0-based, as updates()
  /// counts), are made infeasible.
  void inject_infeasible_qps(long first_update, long count) {
    infeasible_first_update_ = first_update;
    infeasible_updates_ = count;
  }

  /// Forgets the last good plan (a fresh start of locomotion); the counters stay.
  void forget_plan() { plan_steps_ = 0; }
  /// Time passes by dt_s (once per tick).
  void advance(double dt_s) { time_since_plan_s_ += dt_s; }

  /// One update: fault injection when due, mpc.update(input), then review() of its output for a
  /// plan of `steps` steps of dt_s. f_cmd_world_N receives the forces to command.
  const MpcOutput& update(ConvexMpc& mpc, const MpcInput& input, int steps, double dt_s,
                          std::array<Vec3, kNumLegs>& f_cmd_world_N);
  /// The decision on one update's output (header comment): keeps a good plan and commands its
  /// first forces, or counts the fault and follows the last good plan.
  void review(const MpcOutput& out, int steps, double dt_s, std::array<Vec3, kNumLegs>& f_cmd_world_N);

  /// Writes mpc_status, mpc_qp_status, mpc_fault, mpc_consecutive_faults, mpc_overruns and
  /// mpc_qp_failures of the telemetry.
  void report(ControllerTelemetry& telemetry) const;

  /// The last good update's output (nullptr before the first).
  const MpcOutput* last_good() const { return last_good_; }
  /// MPC updates run so far.
  long updates() const { return updates_; }
  bool fault() const { return fault_; }
  int consecutive_faults() const { return consecutive_faults_; }
  int overruns() const { return overruns_; }
  int qp_failures() const { return qp_failures_; }

 private:
  void follow_previous_plan(std::array<Vec3, kNumLegs>& f_cmd_world_N) const;

  double update_period_s_;
  double time_budget_us_ = 0.0;
  const MpcOutput* last_good_ = nullptr;
  std::array<std::array<Vec3, kNumLegs>, kMaxHorizon> plan_forces_world_N_{};  ///< the last good plan
  int plan_steps_ = 0;              ///< its steps (0: none yet)
  double plan_dt_s_ = 0.0;          ///< its step length
  double time_since_plan_s_ = 0.0;  ///< since the last good update
  MpcStatus status_ = MpcStatus::kOk;
  QpStatus qp_status_ = QpStatus::kOptimal;
  bool fault_ = false;
  int consecutive_faults_ = 0, overruns_ = 0, qp_failures_ = 0;
  long updates_ = 0;
  long infeasible_first_update_ = -1, infeasible_updates_ = 0;
};

}  // namespace cmpc
