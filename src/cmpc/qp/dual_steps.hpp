#pragma once
// The two steps the dual active-set solvers (DualActiveSetSolver, LeastDistanceSolver) share,
// whatever coordinates they iterate in: choosing the row to add, and Goldfarb-Idnani's ratio
// test over the working set's multipliers. Internal to src/cmpc/qp; allocation free.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "cmpc/qp/qp_types.hpp"

namespace cmpc::dual_steps {

/// The inactive, non-ignored row violated most in the row-normalised metric |c_i U - bound| / |c_i|,
/// counting only violations above tol * max(1, |c_i U| / |c_i|, |bound| / |c_i|); -1 when none is.
/// \param cx C U (m), row_norm |c_i| (m), working_set / ignored one flag per row.
/// \param[out] side kRowAtLower or kRowAtUpper: the bound the chosen row violates.
inline int most_violated_row(int m, const double* cx, const double* row_norm, const double* lb, const double* ub,
                             const std::int8_t* working_set, const std::int8_t* ignored, double tol,
                             std::int8_t* side) {
  int best = -1;
  double best_violation = 0.0;
  for (int i = 0; i < m; ++i) {
    if (working_set[i] != kRowInactive || ignored[i]) continue;
    const double below = lb[i] - cx[i], above = cx[i] - ub[i];
    if (!(below > 0.0 || above > 0.0)) continue;  // also skips NaN
    const double inv_norm = 1.0 / row_norm[i];
    const double v = std::max(below, above) * inv_norm;
    if (!(v > best_violation)) continue;
    double scale = std::max(1.0, std::abs(cx[i]) * inv_norm);
    scale = std::max(scale, std::abs(below > above ? lb[i] : ub[i]) * inv_norm);
    if (v <= tol * scale) continue;
    best_violation = v;
    best = i;
    *side = below > above ? kRowAtLower : kRowAtUpper;
  }
  return best;
}

/// Goldfarb-Idnani's dual step limit t1: how far the multipliers lam of the first q working-set
/// positions can move along -r before one reaches zero, and which position that is (-1 and
/// +inf when none blocks). Entries of r below ratio_tolerance * max(1, max |r|) count as zero;
/// equality rows (equality_row of their row active_row[j]) never block.
struct BlockingRow {
  double step = std::numeric_limits<double>::infinity();
  int position = -1;
};

inline BlockingRow dual_ratio_test(int q, const double* lam, const double* r, const int* active_row,
                                   const std::int8_t* equality_row, double ratio_tolerance) {
  double r_max = 1.0;
  for (int j = 0; j < q; ++j) r_max = std::max(r_max, std::abs(r[j]));
  const double r_scale = ratio_tolerance * r_max;
  BlockingRow blocking;
  for (int j = 0; j < q; ++j) {
    if (equality_row[active_row[j]] || !(r[j] > r_scale)) continue;
    const double t = lam[j] / r[j];
    if (t < blocking.step) {
      blocking.step = t;
      blocking.position = j;
    }
  }
  return blocking;
}

/// Refinement passes at most.
inline constexpr int kMaxRefinementPasses = 3;

/// After an optimal stop whose residuals, recomputed from the data, miss the tolerances: up to
/// kMaxRefinementPasses refinement passes on the final working set, keeping the better point
/// when a pass makes no progress; a point that still misses them is a numerical failure (never
/// a silent wrong answer). `save` / `restore` keep and bring back the iterate, `refine` is one
/// pass, `evaluate` recomputes the residuals into *info.
template <class Save, class Restore, class Refine, class Evaluate>
void refine_until_within_tolerance(const QpSettings& settings, QpInfo* info, Save save, Restore restore,
                                   Refine refine, Evaluate evaluate) {
  if (info->status != QpStatus::kOptimal) return;
  double ratio = kkt_tolerance_ratio(*info, settings);
  for (int pass = 0; pass < kMaxRefinementPasses && ratio > 1.0; ++pass) {
    save();
    refine();
    evaluate();
    const double refined = kkt_tolerance_ratio(*info, settings);
    if (!(refined < ratio)) {  // no progress (or NaN): keep the better point
      restore();
      evaluate();
      break;
    }
    ratio = refined;
  }
  if (ratio > 1.0) info->status = QpStatus::kNumericalFailure;
}

}  // namespace cmpc::dual_steps
