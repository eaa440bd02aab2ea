// Heading from the quaternion (what the chip computes) and from the thesis's angles (eq 3.4).
#include "golden/algorithms/method1/heading.hpp"

#include <cmath>
#include <numbers>

namespace wf::golden::method1 {

Vec3 heading_from_quaternion(const Quaternion& q, const Vec3& axis_imu) { return rotate(q, axis_imu); }

Vec3 heading_eq34(double yaw_rad, double pitch_rad, double roll_rad) {
  const double cps = std::cos(yaw_rad), sps = std::sin(yaw_rad);
  const double cph = std::cos(pitch_rad), sph = std::sin(pitch_rad);
  const double cth = std::cos(roll_rad), sth = std::sin(roll_rad);
  return {-cps * sph * sth - sps * cth, -sps * sph * sth + cps * cth, cph * sth};
}

Quaternion axis_angle(const Vec3& axis_unit, double angle_rad) {
  const double s = std::sin(0.5 * angle_rad);
  return {std::cos(0.5 * angle_rad), axis_unit.x() * s, axis_unit.y() * s, axis_unit.z() * s};
}

Quaternion quaternion_from_thesis_angles(double yaw_rad, double pitch_rad, double roll_rad) {
  const Quaternion yaw = axis_angle(Vec3::UnitZ(), yaw_rad);
  const Quaternion pitch = axis_angle(Vec3::UnitY(), -pitch_rad);
  const Quaternion roll = axis_angle(Vec3::UnitX(), roll_rad);
  const Quaternion reference = axis_angle(Vec3::UnitX(), -0.5 * std::numbers::pi);
  return multiply(multiply(multiply(yaw, pitch), roll), reference);
}

}  // namespace wf::golden::method1
