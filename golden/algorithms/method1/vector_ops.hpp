#pragma once
// The few vector and quaternion operations the Method 1 filters use, written out component by
// component so the fixed-point model can mirror each multiply and add (no library quaternion algebra).
#include "golden/common/records/samples.hpp"

#include <cmath>

namespace wf::golden::method1 {

/// Quaternion components (w + x i + y j + z k); unit quaternions rotate sensor axes into earth axes.
struct Quaternion {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// a . b
inline double dot(const Vec3& a, const Vec3& b) { return a.x() * b.x() + a.y() * b.y() + a.z() * b.z(); }

/// a x b
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x()};
}

/// |a|^2
inline double norm_squared(const Vec3& a) { return dot(a, a); }

/// a / |a|; the zero vector stays zero (callers test for zero first where it matters).
inline Vec3 normalised(const Vec3& a) {
  const double n2 = norm_squared(a);
  if (!(n2 > 0.0)) return Vec3::Zero();
  return a * (1.0 / std::sqrt(n2));
}

/// q / |q|; a zero quaternion becomes the identity.
inline Quaternion normalised(const Quaternion& q) {
  const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (!(n2 > 0.0)) return {};
  const double inv = 1.0 / std::sqrt(n2);
  return {q.w * inv, q.x * inv, q.y * inv, q.z * inv};
}

/// Hamilton product a * b.
inline Quaternion multiply(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

/// q * (0, v): the quaternion derivative term of a body-frame rate v.
inline Quaternion multiply_vector(const Quaternion& q, const Vec3& v) {
  return {-q.x * v.x() - q.y * v.y() - q.z * v.z(), q.w * v.x() + q.y * v.z() - q.z * v.y(),
          q.w * v.y() - q.x * v.z() + q.z * v.x(), q.w * v.z() + q.x * v.y() - q.y * v.x()};
}

/// R(q) v: sensor-frame vector v expressed in earth axes (R = rotation matrix of unit q).
inline Vec3 rotate(const Quaternion& q, const Vec3& v) {
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  return {(1.0 - 2.0 * (yy + zz)) * v.x() + 2.0 * (xy - wz) * v.y() + 2.0 * (xz + wy) * v.z(),
          2.0 * (xy + wz) * v.x() + (1.0 - 2.0 * (xx + zz)) * v.y() + 2.0 * (yz - wx) * v.z(),
          2.0 * (xz - wy) * v.x() + 2.0 * (yz + wx) * v.y() + (1.0 - 2.0 * (xx + yy)) * v.z()};
}

/// R(q)^T v: earth-frame vector v expressed in sensor axes.
inline Vec3 rotate_inverse(const Quaternion& q, const Vec3& v) {
  return rotate(Quaternion{q.w, -q.x, -q.y, -q.z}, v);
}

/// Conversion to Eigen for reporting and tests (not used inside the filters).
inline Quat to_eigen(const Quaternion& q) { return Quat(q.w, q.x, q.y, q.z); }

/// Conversion from Eigen for tests and initial values.
inline Quaternion from_eigen(const Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace wf::golden::method1
