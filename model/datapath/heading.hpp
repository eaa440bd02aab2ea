#pragma once
// Heading (eq 3.4): h = R(q) * a, the capsule long axis a (an IMU axis) turned into the earth
// frame, computed from the quaternion without trigonometry (homogeneous form: |h| = |q|^2).
#include "model/datapath/registers.hpp"

#include <array>
#include <cstdint>

namespace wf::model {

/// The heading block: one column of the rotation matrix of q.
class HeadingBlock {
 public:
  /// h = R(q) * e_axis in Heading raw; q in Quat raw (w, x, y, z); axis 0, 1, 2 = x, y, z.
  /// No status bit: for the normalized q the chip holds, |h| = |q|^2 lies far inside Heading (a q off
  /// the unit sphere, which only a test can pass, saturates silently).
  static std::array<std::int64_t, 3> step(const std::array<std::int64_t, 4>& q, std::int64_t axis);
};

}  // namespace wf::model
