#pragma once
// Lumen centre-line paths parametrized by arc length: line, polyline with rounded corners, helix and
// Catmull-Rom spline. Positions are in the lumen frame (the undisturbed gut), metres.
#include "golden/common/records/samples.hpp"

#include <memory>
#include <string>
#include <vector>

namespace wf::golden {

/// Which centre-line shape a path has.
enum class PathKind { kLine, kPolyline, kHelix, kSpline };

/// Settings of the lumen centre line ([path] in a scenario). Lengths in m.
struct PathSettings {
  PathKind kind = PathKind::kLine;
  Vec3 start_m{0.0, 0.05, 0.08};   ///< line: first point
  Vec3 direction{1.0, 0.0, 0.0};   ///< line: direction (normalized on use)
  double length_m = 0.15;          ///< line: length
  std::vector<Vec3> points_m{};    ///< polyline / spline: points the centre line passes through
  double corner_radius_m = 0.01;   ///< polyline: fillet radius at each corner (shrunk to fit short legs)
  Vec3 center_m{0.05, 0.05, 0.08}; ///< helix: point on its axis at the height of the first path point
  Vec3 axis{0.0, 0.0, 1.0};        ///< helix: axis direction
  double radius_m = 0.04;          ///< helix: radius
  double pitch_m = 0.01;           ///< helix: rise per turn along the axis
  double turns = 1.0;              ///< helix: number of turns
  double start_angle_rad = 0.0;    ///< helix: angle of the first point about the axis
  double lumen_diameter_m = 0.025; ///< inner diameter of the relaxed gut (small bowel ≈ 2.5 cm)
};

/// A point of the centre line: position and unit tangent (direction of increasing arc length).
struct PathPoint {
  Vec3 p = Vec3::Zero();
  Vec3 t = Vec3::UnitX();
};

/// A centre line parametrized by arc length s in [0, length()].
class Path {
 public:
  virtual ~Path() = default;
  /// Total arc length, m.
  virtual double length() const = 0;
  /// Position and tangent at arc length s (clamped to [0, length()]).
  virtual PathPoint at(double s) const = 0;
};

/// Builds the path described by `settings`; throws std::invalid_argument when it is degenerate.
std::unique_ptr<Path> make_path(const PathSettings& settings);

}  // namespace wf::golden
