#pragma once
// Percentiles of timing samples (the MPC solve times of a run, the bench's update times).
#include <span>

namespace cmpc {

/// The q-quantile (0 <= q <= 1) of samples sorted in ascending order, by the nearest rank: the
/// sample at index round(q (n - 1)); q = 0.5 is the median, q = 1 the largest. `sorted` must not
/// be empty.
double percentile_of_sorted(std::span<const double> sorted, double q);

}  // namespace cmpc
