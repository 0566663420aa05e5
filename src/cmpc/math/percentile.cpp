#include "cmpc/math/percentile.hpp"

#include <algorithm>
#include <cstddef>

namespace cmpc {

double percentile_of_sorted(std::span<const double> sorted, double q) {
  const std::size_t last = sorted.size() - 1;
  return sorted[std::min(last, static_cast<std::size_t>(q * static_cast<double>(last) + 0.5))];
}

}  // namespace cmpc
