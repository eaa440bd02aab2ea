// Odometry (eq 3.5, 3.6) and the Method 1 pipeline on synthetic runs: straight line with a camera
// scale error, relative (gut) motion, cameras out of contact, timer wrap.
#include "golden/common/config/load.hpp"
#include "golden/algorithms/method1/heading.hpp"
#include "golden/algorithms/method1/method1.hpp"
#include "golden/algorithms/method1/odometry.hpp"
#include "tests/method1/synthetic_imu.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace wf::golden {
namespace {

CameraReport cam(int dx, int squal) {
  CameraReport c;
  c.dx = static_cast<std::int8_t>(dx);
  c.squal = static_cast<std::uint8_t>(squal);
  return c;
}

TEST(Odometry, CombinesOnlyCamerasInContact) {
  OdometryConfig s;
  const std::vector<CameraReport> cams = {cam(10, 0), cam(4, 30), cam(6, 80), cam(-100, 0)};
  s.combine = "mean";
  auto d = method1::combine_cameras(cams, s, 1.0);
  EXPECT_EQ(d.cameras_in_contact, 2);
  EXPECT_DOUBLE_EQ(d.d_mx_m, 5.0);
  s.combine = "best";
  EXPECT_DOUBLE_EQ(method1::combine_cameras(cams, s, 1.0).d_mx_m, 6.0);
  s.combine = "median";
  const std::vector<CameraReport> three = {cam(1, 9), cam(50, 9), cam(3, 9)};
  EXPECT_DOUBLE_EQ(method1::combine_cameras(three, s, 2.0).d_mx_m, 6.0);
  const std::vector<CameraReport> none = {cam(10, 0), cam(20, 0)};
  EXPECT_EQ(method1::combine_cameras(none, s, 1.0).cameras_in_contact, 0);
  EXPECT_DOUBLE_EQ(method1::combine_cameras(none, s, 1.0).d_mx_m, 0.0);
}

TEST(Odometry, StepsAlongHeading) {
  method1::Odometry o(Vec3(1, 2, 3));
  o.step(2.0, Vec3(0, 0, 1));
  o.step(-1.0, Vec3(1, 0, 0));
  EXPECT_LT((o.position() - Vec3(0, 2, 5)).norm(), 1e-15);
}

/// Straight line along earth direction `dir` (capsule x axis along it), `length_m` at `speed`, cameras
/// reporting counts with a relative scale error; 4 cameras, two in contact.
RunData line_run(const Vec3& dir, double length_m, double speed_mps, double scale_error, double still_s) {
  test::SyntheticWorld w;
  w.gyro_noise_dps = 0.05;
  w.accel_noise_mps2 = 0.01;
  w.mag_noise_uT = 0.2;
  const double m_per_count = FusionConfig{}.dx_coef * units::kMPerCm;
  // Attitude: IMU z axis (the long axis, thesis mounting) along dir, IMU x horizontal.
  const Vec3 a = dir.normalized();
  const Vec3 b = Vec3::UnitZ().cross(a).normalized();
  const Vec3 c = a.cross(b);
  Eigen::Matrix3d R;
  R.col(0) = b;
  R.col(1) = c;
  R.col(2) = a;
  const auto q = method1::from_eigen(Quat(R));
  const std::size_t still = static_cast<std::size_t>(still_s / w.sample_period_s);
  const std::size_t moving = static_cast<std::size_t>(length_m / speed_mps / w.sample_period_s);
  double residual = 0.0;  // sub-count carry so counts integrate exactly
  return test::synthesize(w, still + moving, [&](std::size_t i) {
    test::MotionSample m;
    m.q = q;
    double counts = 0.0;
    if (i >= still) {
      residual += speed_mps * w.sample_period_s * (1.0 + scale_error) / m_per_count;
      counts = std::round(residual);
      residual -= counts;
    }
    const int k = static_cast<int>(counts);
    m.cameras = {cam(k, 60), cam(0, 0), cam(k, 40), cam(0, 0)};
    return m;
  });
}

TEST(Method1, StraightLineDistanceErrorEqualsCameraScaleError) {
  const Config config = default_config();
  const Vec3 dir = Vec3(1, 1, 0.2).normalized();
  const RunData run = line_run(dir, 0.6, 0.01, -0.037, 5.0);
  const auto out = method1::run_method1(run, config, method1::AhrsKind::kHardware);
  ASSERT_FALSE(out.empty());
  const Vec3 end = out.back().p_m;
  EXPECT_NEAR(end.norm(), 0.6 * (1 - 0.037), 0.6 * 0.001);
  EXPECT_LT(test::angle_deg(end, dir), 1.0);
  for (const auto& s : out) ASSERT_NEAR(s.heading.norm(), 1.0, 1e-9);
}

TEST(Method1, RelativeMotionGivesNoFalseMotion) {
  // Gut motion: the capsule swings and shakes with the gut; the cameras see no motion of the wall.
  test::SyntheticWorld w;
  w.gyro_noise_dps = 0.05;
  w.accel_noise_mps2 = 0.02;
  const RunData run = test::synthesize(w, 50 * 30, [](std::size_t i) {
    test::MotionSample m;
    const double t = static_cast<double>(i) * 0.02;
    const double angle = 0.4 * std::sin(2 * std::numbers::pi * 0.25 * t);
    m.q = method1::axis_angle(Vec3(0, 1, 0), angle);
    m.omega_radps = Vec3(0, 0.4 * 2 * std::numbers::pi * 0.25 * std::cos(2 * std::numbers::pi * 0.25 * t), 0);
    m.accel_earth_mps2 = Vec3(0.5 * std::sin(3 * t), 0, 0.3 * std::cos(2 * t));
    m.cameras = {cam(0, 50), cam(0, 50), cam(0, 0), cam(0, 0)};
    return m;
  });
  const auto out = method1::run_method1(run, default_config(), method1::AhrsKind::kHardware);
  double worst = 0;
  for (const auto& s : out) worst = std::max(worst, s.p_m.norm());
  EXPECT_LT(worst, 1e-3);
}

TEST(Method1, NoContactNoMotion) {
  RunData run = line_run(Vec3::UnitX(), 0.1, 0.01, 0.0, 1.0);
  for (auto& s : run.capsule)
    for (auto& c : s.cameras) c.squal = 0;
  const auto out = method1::run_method1(run, default_config(), method1::AhrsKind::kMadgwick);
  EXPECT_EQ(out.back().p_m.norm(), 0.0);
}

TEST(Method1, StartPositionAndFrameYaw) {
  Config config = default_config();
  config.odometry.start_position_mm = {10, 20, 30};
  config.odometry.frame_yaw_deg = 90;  // output x = AHRS y, output y = -AHRS x
  const RunData run = line_run(Vec3::UnitX(), 0.1, 0.01, 0.0, 4.0);
  const auto out = method1::run_method1(run, config, method1::AhrsKind::kHardware);
  const Vec3 d = out.back().p_m - Vec3(0.010, 0.020, 0.030);
  EXPECT_NEAR(d.y(), 0.1, 5e-4);
  EXPECT_NEAR(d.x(), 0.0, 2e-3);
}

TEST(Method1, TimesFromTimerUnwrap) {
  std::vector<CapsuleSample> c(4);
  c[0].timer = 65500;
  c[1].timer = 65520;
  c[2].timer = 4;  // wrapped: +20 ticks
  c[3].timer = 24;
  const auto t = method1::times_from_timer(c, 1000.0);
  EXPECT_DOUBLE_EQ(t[0], 0.0);
  EXPECT_DOUBLE_EQ(t[2], 0.040);
  EXPECT_DOUBLE_EQ(t[3], 0.060);
}

TEST(Method1, LostFramesSkippedAndTimedByTimer) {
  RunData run = line_run(Vec3::UnitY(), 0.05, 0.01, 0.0, 3.0);
  for (std::size_t i = 0; i < run.capsule.size(); i += 7) run.capsule[i].delivered = false;
  const auto out = method1::run_method1(run, default_config(), method1::AhrsKind::kHardware);
  std::size_t delivered = 0;
  double last_delivered_t = 0;
  for (const auto& s : run.capsule) {
    delivered += s.delivered;
    if (s.delivered) last_delivered_t = s.t_s;
  }
  ASSERT_EQ(out.size(), delivered);
  EXPECT_NEAR(out.back().t_s, last_delivered_t, 1e-9);
}

}  // namespace
}  // namespace wf::golden

namespace wf::golden {
namespace {

TEST(Method1, StillStartGyroBias) {
  std::vector<method1::ImuReading> r(200);
  for (std::size_t i = 0; i < r.size(); ++i) {
    r[i].t_s = 0.02 * static_cast<double>(i);
    r[i].gyro_radps = Vec3(0.03, -0.01, 0.002) + Vec3::Constant(i % 2 ? 1e-4 : -1e-4);
  }
  EXPECT_LT((method1::still_start_gyro_bias(r, 1.5, 0.005) - Vec3(0.03, -0.01, 0.002)).norm(), 1e-5);
  r[10].gyro_radps.x() = 1.0;  // motion inside the window: no estimate
  EXPECT_EQ(method1::still_start_gyro_bias(r, 1.5, 0.005), Vec3::Zero());
  EXPECT_EQ(method1::still_start_gyro_bias(r, 0.0, 0.005), Vec3::Zero());
}

}  // namespace
}  // namespace wf::golden

namespace wf::golden {
namespace {

TEST(Method1, ClippedMagnetometerIsNotUsedAndYawAligns) {
  RunData run = line_run(Vec3(0, 1, 0), 0.1, 0.01, 0.0, 4.0);
  for (auto& s : run.capsule) s.mag[2] = 32747;  // clipped at the AK8963's full scale (Method 2 magnet)
  Config config = default_config();
  config.odometry.start_heading = {0, 1, 0};  // no magnetometer: yaw from the known start heading
  const auto out = method1::run_method1(run, config, method1::AhrsKind::kHardware);
  for (const auto& s : out) {
    ASSERT_TRUE(s.p_m.allFinite() && s.heading.allFinite());
    ASSERT_TRUE(s.magnetometer_ignored);
  }
  EXPECT_NEAR(out.back().p_m.y(), 0.1, 1e-3);
  EXPECT_NEAR(out.back().p_m.x(), 0.0, 2e-3);
}

}  // namespace
}  // namespace wf::golden
