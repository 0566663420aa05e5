#pragma once
// splitmix64 draws: a small, portable, well-mixed generator for the sweep's variants and the random
// operator's programs. std:: distributions differ between standard libraries; these draws must not
// (a variant is reproducible from its seed on any machine).
#include <array>
#include <cstdint>

namespace cmpc::scenario {

class Draws {
 public:
  explicit Draws(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [r[0], r[1]).
  double uniform(const std::array<double, 2>& r) { return r[0] + (r[1] - r[0]) * uniform(); }
  /// Uniform integer in [0, n) (n >= 1; the modulo bias is below 2^-40 for the small n used here).
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }

 private:
  std::uint64_t state_;
};

}  // namespace cmpc::scenario
