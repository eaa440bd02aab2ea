#pragma once
// One localization problem: the healthy sensors, their averaged readings and the pairwise-difference
// residuals of eq 5.5–5.9. Differences cancel any field common to all sensors (the geomagnetic field).
//
// All pairs: E_L = sum_{i<j} |d_i - d_j|^2 with d_i = B_im - B_i (eq 5.8, 5.9). The identity
//   sum_{i<j} |d_i - d_j|^2 = N * sum_i |d_i - mean(d)|^2
// gives the same cost with 3N residuals r_i = sqrt(N) (d_i - mean d) instead of 3N(N-1)/2, and the
// PSO evaluates it in O(N) instead of O(N^2). Adjacent pairs are evaluated pair by pair.
#include "golden/algorithms/magnetic/dipole.hpp"
#include "golden/algorithms/magnetic/settings.hpp"

#include <Eigen/Core>

#include <array>
#include <utility>
#include <vector>

namespace wf::golden::magnetic {

/// Residual vector and its Jacobian with respect to (position 3, h 3, bt 1), h treated as free.
struct ResidualJacobian {
  Eigen::VectorXd r;                             ///< residuals, T
  Eigen::Matrix<double, Eigen::Dynamic, 7> J;    ///< dr/d(a, b, c, m, n, p, bt): T/m, T, 1/m^3
};

/// The fix problem for one (averaged) belt reading.
class Problem {
 public:
  /// `active[i]` false drops sensor i (and every pair it is in). `meas_T[i]` is sensor i's field, T.
  Problem(const std::vector<Vec3>& sensors_m, const std::vector<Vec3>& meas_T, const std::vector<bool>& active,
          PairMode mode);

  /// E_L of eq 5.9 for a pose (h unit), T^2.
  double cost(const Vec3& p_m, const Vec3& h, double bt_Tm3) const;
  /// E_L minimized over bt in closed form (the field is linear in bt); writes that bt (may be < 0), T^2.
  double cost_profiled(const Vec3& p_m, const Vec3& h, double* bt_out) const;

  /// Residual vector (|r|^2 == cost) and Jacobian.
  void residuals(const MagnetPose& pose, ResidualJacobian* out, bool with_jacobian) const;
  /// Number of residuals.
  int residual_count() const;
  /// Cost of a zero model field: the size of the measured differential signal, T^2.
  double measurement_cost() const { return measurement_cost_; }
  /// Number of sensors in use.
  int active_count() const { return static_cast<int>(sx_.size()); }
  /// Pairs in use (indices into the active sensors); empty in all-pairs mode.
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  /// Pairs the residuals stand for (N(N-1)/2 in all-pairs mode).
  int pair_count() const;

 private:
  PairMode mode_;
  std::vector<double> sx_, sy_, sz_;   // active sensor positions, m
  std::vector<double> mx_, my_, mz_;   // measurements, centred on their mean in all-pairs mode, T
  std::vector<std::pair<int, int>> pairs_;
  double measurement_cost_ = 0.0;
};

/// Pairs of sensors at the grid pitch (smallest sensor distance, within 1 %), over `positions`.
std::vector<std::pair<int, int>> adjacent_pairs(const std::vector<Vec3>& positions);

}  // namespace wf::golden::magnetic
