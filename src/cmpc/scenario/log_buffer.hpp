#pragma once
// log.csv (docs/outputs.md): one row per logged controller tick, buffered in memory that is
// allocated once before the run (no I/O or allocation while the simulation runs) and written
// after it with fixed formatting, so that the same scenario and seed give byte-identical files.
#include <string>
#include <vector>

#include "cmpc/control/io.hpp"

namespace cmpc::scenario {

/// Everything one row holds (the true state, the command, the controller's telemetry).
struct LogSample {
  double t_s = 0.0;
  const OperatorCommand* command = nullptr;
  const BodyState* truth = nullptr;
  const ControllerTelemetry* telemetry = nullptr;
  const Vec12* q_rad = nullptr;       ///< true joint angles
  const Vec12* dq_radps = nullptr;    ///< true joint speeds
  const Vec12* tau_Nm = nullptr;      ///< applied torques (after the motor model)
  std::array<bool, kNumLegs> true_contact{};
  double terrain_z_m = 0.0;           ///< terrain height under the trunk
};

class LogBuffer {
 public:
  /// Room for max_rows rows; timing columns are written as 0 when deterministic is set.
  LogBuffer(std::size_t max_rows, bool deterministic);
  /// No room: a run that keeps no log.
  LogBuffer() : LogBuffer(0, true) {}
  /// Appends a row (ignored when full). No allocation.
  void append(const LogSample& s);
  std::size_t rows() const { return rows_; }
  /// Writes the CSV; throws std::runtime_error when the file cannot be written.
  void write_csv(const std::string& path) const;
  /// The column names in order.
  static const std::vector<std::string>& columns();

 private:
  std::size_t max_rows_, rows_ = 0;
  bool deterministic_;
  std::vector<double> values_;  ///< rows x columns
};

}  // namespace cmpc::scenario
