#pragma once
// Method 1's output frame: the AHRS earth frame (x magnetic north, y west, z up) turned about z by
// [odometry] frame_yaw_deg, or by the yaw that points the heading at the end of the AHRS start-up ramp
// along [odometry] start_heading (for runs with no usable magnetometer), and shifted to
// [odometry] start_position_mm. A host step after the odometry: the float pipeline and the chip driver
// both apply this one function to their own headings and positions.
#include "golden/algorithms/method1/vector_ops.hpp"
#include "golden/common/config/config.hpp"

#include <vector>

namespace wf::golden::method1 {

/// A rigid map from the AHRS earth frame to the output frame.
struct OutputFrame {
  Quaternion rotation;           ///< rotation about z, AHRS earth -> output
  Vec3 start_m = Vec3::Zero();   ///< P_0 of eq 3.6 in the output frame, m
  /// Heading in the output frame.
  Vec3 heading(const Vec3& h_earth) const { return rotate(rotation, h_earth); }
  /// Position (odometry from the origin in the AHRS earth frame, m) in the output frame, m.
  Vec3 position(const Vec3& p_earth_m) const { return start_m + rotate(rotation, p_earth_m); }
};

/// The output frame for a run whose AHRS-frame headings at times `t_s` are `headings` (same length).
OutputFrame output_frame(const std::vector<double>& t_s, const std::vector<Vec3>& headings, const Config& config);

}  // namespace wf::golden::method1
