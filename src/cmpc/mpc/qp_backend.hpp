#pragma once
// The MPC's narrow view of a QP solver (STYLE.md "a narrow QpBackend interface"): one object
// sized at construction, solve() on a CondensedQp, the final working set for the next warm start.
// The solver is chosen by MpcParams::solver; all are ours (src/cmpc/qp). The least-distance
// solver gets C row-compressed (CondensedQp::C_rows), the others the dense C.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "cmpc/mpc/mpc_params.hpp"
#include "cmpc/qp/qp_types.hpp"

namespace cmpc {

struct CondensedQp;
class DualActiveSetSolver;
class InteriorPointSolver;
class LeastDistanceSolver;
class HessianFactor;

class QpBackend {
 public:
  QpBackend(QpSolverKind kind, int max_variables, int max_constraints, int max_iterations);
  ~QpBackend();
  QpBackend(const QpBackend&) = delete;
  QpBackend& operator=(const QpBackend&) = delete;

  /// Solves qp (its used top-left part). `warm` is empty (cold start) or one int8 per row.
  QpInfo solve(const CondensedQp& qp, Eigen::Ref<Eigen::VectorXd> U, std::span<const std::int8_t> warm);
  /// The same QP with H given by a factor instead of qp.H (the stage-wise form, least_distance
  /// only; another backend returns kInvalidInput).
  QpInfo solve(HessianFactor& factor, const CondensedQp& qp, Eigen::Ref<Eigen::VectorXd> U,
               std::span<const std::int8_t> warm);
  /// Working set of the last solve, one int8 per row (kRowInactive / kRowAtLower / kRowAtUpper).
  std::span<const std::int8_t> working_set() const;
  QpSolverKind kind() const { return kind_; }

 private:
  QpSolverKind kind_;
  std::unique_ptr<LeastDistanceSolver> least_distance_;
  std::unique_ptr<DualActiveSetSolver> active_set_;
  std::unique_ptr<InteriorPointSolver> interior_point_;
  Eigen::VectorXd lambda_;
};

}  // namespace cmpc
