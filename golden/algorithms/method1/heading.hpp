#pragma once
// The capsule's heading (eq 3.4): the direction of its long axis in earth axes.
//
// From the quaternion: h = R(q) a, where a is the long axis in IMU axes (the thesis's prototype has it
// on the IMU z axis, so h = R(q) z; the simulator's capsule has it on x). No trigonometry.
//
// The thesis's angles (eq 3.4: yaw psi, pitch phi, roll theta) describe the same attitude as
//   q = Rz(psi) * Ry(-phi) * Rx(theta) * Rx(-90 deg)
// (yaw about earth up, pitch positive nose-up, i.e. a negative turn about y, roll about x, applied to a
// reference pose with the IMU z axis along earth y). With that q, R(q) z equals eq 3.4 exactly; the
// test tests/method1/test_heading.cpp proves it.
#include "golden/algorithms/method1/vector_ops.hpp"

namespace wf::golden::method1 {

/// h = R(q) a: the long axis `axis_imu` (unit, IMU axes) in earth axes.
Vec3 heading_from_quaternion(const Quaternion& q, const Vec3& axis_imu);

/// eq 3.4: the heading from yaw psi, pitch phi and roll theta (rad).
Vec3 heading_eq34(double yaw_rad, double pitch_rad, double roll_rad);

/// The quaternion of the thesis's angles (convention above), for tests and conversions.
Quaternion quaternion_from_thesis_angles(double yaw_rad, double pitch_rad, double roll_rad);

/// Rotation by `angle_rad` about a unit axis, as a quaternion.
Quaternion axis_angle(const Vec3& axis_unit, double angle_rad);

}  // namespace wf::golden::method1
