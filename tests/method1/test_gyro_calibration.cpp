// Gyroscope scale fit: a simulated IMU whose per-axis scale error and residual bias are known, turned
// about every axis with a steady field, gives them back from its own accelerometer and magnetometer.
#include "golden/algorithms/method1/gyro_calibration.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace wf::golden::method1 {
namespace {

/// Sample period of the capsule IMU, s (50 Hz).
constexpr double kDt = 0.02;

/// What the synthetic IMU gets wrong and how noisy it is (the MPU-9250 figures of golden/testbed/imu.hpp).
struct SyntheticGyro {
  Vec3 scale = Vec3(1.012, 0.991, 1.007);  ///< true rate = scale * (reading - bias)
  Vec3 bias_radps = Vec3(2e-4, -1e-4, 3e-4);
  double gyro_noise_radps = 7.8e-4;        ///< 0.01 deg/s/sqrt(Hz) over 20 Hz
  double accel_noise_mps2 = 1.3e-2;        ///< 300 ug/sqrt(Hz) over 20 Hz
  double mag_noise_uT = 0.6;
  double rate_scale = 1.0;                 ///< multiplies the tumbling rates (0: still)
};

/// Readings of a capsule tumbling for `seconds` (rates of the calibration rotation, ~17/11/7 deg/s).
std::vector<ImuReading> tumble(const SyntheticGyro& g, double seconds) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto noise = [&](double sd) {
    const double x = n01(rng), y = n01(rng), z = n01(rng);
    return Vec3(sd * x, sd * y, sd * z);
  };
  const Vec3 up_g(0.0, 0.0, 9.80665);
  const Vec3 field_uT(20.0, 0.0, -45.0);  // north and down, earth axes (north, west, up)
  Quat q = Quat::Identity();
  std::vector<ImuReading> out;
  const int n = static_cast<int>(seconds / kDt);
  for (int i = 0; i < n; ++i) {
    const double t = i * kDt;
    const Vec3 rate(g.rate_scale * (0.30 * std::sin(0.20 * t) + 0.2), g.rate_scale * 0.25 * std::cos(0.13 * t),
                    g.rate_scale * (0.15 * std::sin(0.07 * t + 1.0) + 0.1));
    if (i > 0) {
      const double a = rate.norm() * kDt;
      if (a > 0.0) q = (q * Quat(Eigen::AngleAxisd(a, rate.normalized()))).normalized();
    }
    ImuReading r;
    r.t_s = t;
    r.dt_s = i > 0 ? kDt : 0.0;
    r.gyro_radps = rate.cwiseQuotient(g.scale) + g.bias_radps + noise(g.gyro_noise_radps);
    r.accel_mps2 = q.conjugate() * up_g + noise(g.accel_noise_mps2);
    r.mag_uT = q.conjugate() * field_uT + noise(g.mag_noise_uT);
    out.push_back(r);
  }
  return out;
}

TEST(GyroScaleFit, RecoversPerAxisScaleWithinATenthOfAPercent) {
  const SyntheticGyro g;
  const GyroScaleFit fit = fit_gyro_scale(tumble(g, 120.0));
  ASSERT_TRUE(fit.ok);
  std::printf("scale %.5f %.5f %.5f (true %.5f %.5f %.5f), rms tilt %.3f yaw %.3f deg over %.0f deg turned, %d compared\n",
              fit.scale.x(), fit.scale.y(), fit.scale.z(), g.scale.x(), g.scale.y(), g.scale.z(),
              fit.rms_tilt_residual_deg, fit.rms_yaw_residual_deg, fit.rotation_deg, fit.compared);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(fit.scale[a] / g.scale[a], 1.0, 1e-3) << "axis " << a;
  EXPECT_LT((fit.residual_bias_radps - g.bias_radps).norm(), 1e-4);
  EXPECT_LT(fit.rms_tilt_residual_deg, 0.2);  // the TRIAD reference's own noise: accelerometer (tilt)
  EXPECT_LT(fit.rms_yaw_residual_deg, 3.0);   // and the horizontal field (yaw)
}

TEST(GyroScaleFit, AStillRecordIsRefused) {
  SyntheticGyro g;
  g.rate_scale = 0.0;
  const GyroScaleFit fit = fit_gyro_scale(tumble(g, 30.0));
  EXPECT_FALSE(fit.ok);
  EXPECT_EQ(fit.scale, Vec3::Ones());
}

TEST(GyroScaleFit, NoFieldNoReference) {
  std::vector<ImuReading> readings = tumble(SyntheticGyro{}, 60.0);
  for (auto& r : readings) r.mag_uT = Vec3::Zero();  // a clipped magnetometer reads zero
  const GyroScaleFit fit = fit_gyro_scale(readings);
  EXPECT_FALSE(fit.ok);
  EXPECT_EQ(fit.compared, 0);
}

}  // namespace
}  // namespace wf::golden::method1
