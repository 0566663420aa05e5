#include "cmpc/mpc/qp_backend.hpp"

#include "cmpc/mpc/condense.hpp"
#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/qp/interior_point.hpp"
#include "cmpc/qp/least_distance.hpp"

namespace cmpc {

QpBackend::QpBackend(QpSolverKind kind, int max_variables, int max_constraints, int max_iterations)
    : kind_(kind), lambda_(Eigen::VectorXd::Zero(max_constraints)) {
  QpSettings settings;
  settings.max_iterations = max_iterations;
  if (kind == QpSolverKind::kLeastDistance)
    least_distance_ = std::make_unique<LeastDistanceSolver>(max_variables, max_constraints, settings,
                                                            ConstraintInput::kCompressed);
  else if (kind == QpSolverKind::kDualActiveSet)
    active_set_ = std::make_unique<DualActiveSetSolver>(max_variables, max_constraints, settings);
  else
    interior_point_ = std::make_unique<InteriorPointSolver>(max_variables, max_constraints, settings);
}

QpBackend::~QpBackend() = default;

QpInfo QpBackend::solve(const CondensedQp& qp, Eigen::Ref<Eigen::VectorXd> U, std::span<const std::int8_t> warm) {
  const int n = qp.num_variables, m = qp.num_constraints;
  const auto H = qp.H.topLeftCorner(n, n);
  if (least_distance_)
    return least_distance_->solve(H, qp.g.head(n), qp.C_rows.head(m, n), qp.lb.head(m), qp.ub.head(m), U,
                                  lambda_.head(m), warm);
  const auto C = qp.C.topLeftCorner(m, n);
  if (active_set_)
    return active_set_->solve(H, qp.g.head(n), C, qp.lb.head(m), qp.ub.head(m), U, lambda_.head(m), warm);
  return interior_point_->solve(H, qp.g.head(n), C, qp.lb.head(m), qp.ub.head(m), U, lambda_.head(m));
}

QpInfo QpBackend::solve(HessianFactor& factor, const CondensedQp& qp, Eigen::Ref<Eigen::VectorXd> U,
                        std::span<const std::int8_t> warm) {
  if (!least_distance_) return QpInfo{};
  const int n = qp.num_variables, m = qp.num_constraints;
  return least_distance_->solve(factor, qp.g.head(n), qp.C_rows.head(m, n), qp.lb.head(m), qp.ub.head(m), U,
                                lambda_.head(m), warm);
}

std::span<const std::int8_t> QpBackend::working_set() const {
  if (least_distance_) return least_distance_->working_set();
  if (active_set_) return active_set_->working_set();
  return interior_point_->working_set();
}

}  // namespace cmpc
