// Heading: R(q) a from the quaternion equals eq 3.4 under the thesis's angle convention.
#include "golden/algorithms/method1/heading.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace wf::golden {
namespace {

TEST(Heading, QuaternionHeadingEqualsEq34) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  for (int i = 0; i < 10000; ++i) {
    const double yaw = u(rng), pitch = 0.5 * u(rng), roll = u(rng);
    const auto q = method1::quaternion_from_thesis_angles(yaw, pitch, roll);
    const Vec3 from_q = method1::heading_from_quaternion(q, Vec3::UnitZ());  // thesis: IMU z axis
    const Vec3 eq34 = method1::heading_eq34(yaw, pitch, roll);
    ASSERT_LT((from_q - eq34).norm(), 1e-12) << yaw << " " << pitch << " " << roll;
    EXPECT_NEAR(from_q.norm(), 1.0, 1e-12);
  }
}

TEST(Heading, ZeroAnglesPointAlongEarthY) {
  const Vec3 h = method1::heading_eq34(0, 0, 0);
  EXPECT_LT((h - Vec3::UnitY()).norm(), 1e-15);
}

TEST(Heading, LongAxisOnXIsTheFirstColumnOfR) {
  // The simulator's capsule: long axis = IMU x. Then h = first column of R(q).
  const auto q = method1::normalised(method1::Quaternion{0.3, -0.5, 0.7, 0.1});
  const Vec3 h = method1::heading_from_quaternion(q, Vec3::UnitX());
  const Vec3 col0(1 - 2 * (q.y * q.y + q.z * q.z), 2 * (q.x * q.y + q.w * q.z), 2 * (q.x * q.z - q.w * q.y));
  EXPECT_LT((h - col0).norm(), 1e-15);
  const Vec3 e = method1::to_eigen(q).toRotationMatrix().col(0);  // independent check
  EXPECT_LT((h - e).norm(), 1e-12);
}

}  // namespace
}  // namespace wf::golden
