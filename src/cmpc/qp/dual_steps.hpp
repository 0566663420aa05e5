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

/// Flags row i from its bounds and its norm |c_i|: equality (lb == ub) and ignored (a numerically
/// zero row, which constrains nothing). False when the row makes the QP infeasible: lb > ub, or a
/// zero row whose bounds do not admit 0 (within primal_tolerance).
inline bool classify_row(double lb, double ub, double row_norm, double primal_tolerance, std::int8_t* equality,
                         std::int8_t* ignored) {
  *equality = lb == ub;
  *ignored = row_norm <= std::numeric_limits<double>::min();
  bool feasible = !(lb > ub);
  // a zero row constrains nothing but must admit 0 between its bounds
  if (*ignored && (lb > primal_tolerance || ub < -primal_tolerance)) feasible = false;
  return feasible;
}

/// The working-set position (of the first q) whose inequality multiplier is most negative below
/// -dual_tolerance * max(1, max |lam|), or -1 when none is: the row to drop. Equality rows
/// (equality_row of their row active_row[j]) are never dropped.
inline int most_negative_multiplier(int q, const double* lam, double max_abs_lam, const int* active_row,
                                    const std::int8_t* equality_row, double dual_tolerance) {
  const double threshold = -dual_tolerance * std::max(1.0, max_abs_lam);
  int worst = -1;
  double worst_value = threshold;
  for (int j = 0; j < q; ++j) {
    if (equality_row[active_row[j]]) continue;
    if (lam[j] < worst_value) {
      worst_value = lam[j];
      worst = j;
    }
  }
  return worst;
}

/// Whether a warm start's entry `side` for a row can seed the working set in pass `pass` (0:
/// equality rows, 1: the others): a bound side (kRowAtLower or kRowAtUpper) of a row that is not
/// ignored, whose bound on that side is finite.
inline bool warm_start_row_usable(std::int8_t side, int pass, std::int8_t equality, std::int8_t ignored, double lb,
                                  double ub) {
  if (side == kRowInactive || ignored || (pass == 0) != (equality != 0)) return false;
  if ((side < 0 && !std::isfinite(lb)) || (side > 0 && !std::isfinite(ub))) return false;
  return side == kRowAtLower || side == kRowAtUpper;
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
