#pragma once
// Global-best particle swarm over (x, y, z, m, n, p) inside OPT_BOUNDS: the thesis's global search.
//
// Update (standard gbest PSO, as the thesis's PSO_OPTIONS c1, c2, w name it):
//   v <- w v + c1 r1 (pbest - x) + c2 r2 (gbest - x),   x <- x + v,   r1, r2 ~ U[0, 1) per dimension.
// The moment components are normalized before each evaluation, so (m, n, p) and k (m, n, p) are the same
// candidate and the unit-length constraint of eq 5.2 never has to be enforced on the swarm.
// Bounds: a coordinate leaving the box is clamped onto the wall and that velocity component is zeroed
// ("absorbing wall"). The box is the physical workspace, so every evaluation stays where the answer may
// be; a minimum on the wall stays reachable (reflection or random re-seeding would bounce away from it);
// zeroing the velocity stops particles from pinning themselves against the wall for many iterations.
#include "golden/algorithms/magnetic/dipole.hpp"
#include "golden/algorithms/magnetic/problem.hpp"
#include "golden/algorithms/magnetic/settings.hpp"

#include <cstdint>

namespace wf::golden::magnetic {

/// Outcome of one PSO run.
struct PsoResult {
  MagnetPose pose;         ///< best candidate (h normalized; bt known or profiled)
  double cost_T2 = 0.0;    ///< its E_L, T^2
  int evaluations = 0;     ///< cost evaluations spent
};

/// Small, portable PRNG (SplitMix64): identical streams on every platform for a given seed.
class SplitMix64 {
 public:
  /// Starts the stream at `seed`.
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  /// Next 64 random bits.
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

/// Runs the swarm on `problem`. With `estimate_strength` bt is solved in closed form for each candidate,
/// otherwise `bt_Tm3` is used. `seed` makes the run reproducible.
PsoResult run_pso(const Problem& problem, const PsoSettings& settings, bool estimate_strength, double bt_Tm3,
                  std::uint64_t seed);

}  // namespace wf::golden::magnetic
