#pragma once
// Synthetic belt readings from the solver's own dipole model, for noise-free tests and benchmarks.
#include "golden/algorithms/magnetic/dipole.hpp"
#include "golden/algorithms/magnetic/pso.hpp"

#include <vector>

namespace wf::golden::magnetic::testing {

/// Field at each sensor from a magnet `pose`, plus a common background field `bg_T` (the earth's), T.
inline std::vector<Vec3> synth_fields(const std::vector<Vec3>& sensors, const MagnetPose& pose,
                                      const Vec3& bg_T = Vec3(20e-6, -5e-6, 42e-6)) {
  std::vector<Vec3> out;
  out.reserve(sensors.size());
  for (const auto& s : sensors) out.push_back(dipole_field(s, pose.p_m, pose.h, pose.bt_Tm3) + bg_T);
  return out;
}

/// A random pose inside the thesis workspace above the belt: x, y in [-3, 15] cm, z in [z_min, 15] cm.
inline MagnetPose random_pose(SplitMix64& rng, double bt_Tm3, double z_min_m = 0.03) {
  MagnetPose p;
  p.p_m = Vec3(-0.03 + 0.18 * rng.uniform(), -0.03 + 0.18 * rng.uniform(), z_min_m + (0.15 - z_min_m) * rng.uniform());
  Vec3 h;
  do {
    h = Vec3(2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1);
  } while (h.norm() < 0.2 || h.norm() > 1.0);
  p.h = h.normalized();
  p.bt_Tm3 = bt_Tm3;
  return p;
}

/// Angle between two directions, degrees.
inline double angle_deg(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / 3.14159265358979323846;
}

}  // namespace wf::golden::magnetic::testing
