#pragma once
// Side-wall camera odometry (eq 3.5, 3.6): D_mx from the cameras that touch the wall, D = D_mx h,
// P <- P + D.
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"

#include <array>
#include <vector>

namespace wf::golden::method1 {

/// Axial displacement of one sample from the camera reports.
struct CameraDisplacement {
  double d_mx_m = 0.0;          ///< D_mx: displacement along the capsule axis, m (0 with no contact)
  int cameras_in_contact = 0;   ///< cameras with squal >= min_squal
};

/// D_mx of one sample: the in-contact cameras' dx combined ("mean", "median" or "best" = highest
/// squal), times the count scale. Cameras out of contact see no wall and are ignored.
CameraDisplacement combine_cameras(const std::vector<CameraReport>& cameras, const OdometryConfig& settings,
                                   double m_per_count);

/// Dead reckoning along the heading.
class Odometry {
 public:
  /// Starts at `start_m`.
  explicit Odometry(const Vec3& start_m = Vec3::Zero()) : p_m_(start_m) {}
  /// eq 3.5 and 3.6: P <- P + D_mx * h (h unit).
  void step(double d_mx_m, const Vec3& heading) { p_m_ += d_mx_m * heading; }
  /// Current position P, m.
  const Vec3& position() const { return p_m_; }

 private:
  Vec3 p_m_;
};

}  // namespace wf::golden::method1
