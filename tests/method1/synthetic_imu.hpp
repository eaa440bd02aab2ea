#pragma once
// Synthetic capsule data for the Method 1 tests (until the simulator exists, and for exact cases):
// an attitude trajectory in the NWU earth frame -> raw MPU-9250 codes and camera reports.
#include "golden/common/records/samples.hpp"
#include "golden/algorithms/method1/vector_ops.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <functional>
#include <random>

namespace wf::golden::test {

/// What the synthetic world looks like.
struct SyntheticWorld {
  double field_uT = 50.0;            ///< geomagnetic magnitude, uT
  double inclination_deg = 60.0;     ///< field dips below horizontal (northern hemisphere)
  double gravity_mps2 = 9.80665;
  double gyro_noise_dps = 0.0;       ///< white noise per sample, deg/s (1 sigma)
  double accel_noise_mps2 = 0.0;
  double mag_noise_uT = 0.0;
  Vec3 gyro_bias_dps = Vec3::Zero();
  Eigen::Matrix3d mag_distortion = Eigen::Matrix3d::Identity();  ///< raw = D * true + offset
  Vec3 mag_offset_uT = Vec3::Zero();
  double sample_period_s = 0.02;
  double timer_hz = 1000.0;
  std::uint32_t seed = 1;
};

/// Earth field in NWU axes, uT.
inline Vec3 earth_field_uT(const SyntheticWorld& w) {
  const double inc = w.inclination_deg * std::numbers::pi / 180.0;
  return w.field_uT * Vec3(std::cos(inc), 0.0, -std::sin(inc));
}

/// Clamps to int16 after rounding.
inline std::int16_t to_code(double v) {
  const double r = std::round(v);
  if (r > 32767.0) return 32767;
  if (r < -32768.0) return -32768;
  return static_cast<std::int16_t>(r);
}

/// One sample of the motion: attitude (sensor -> NWU), body rate (sensor axes, rad/s), linear
/// acceleration (earth, m/s^2), and camera reports.
struct MotionSample {
  method1::Quaternion q;
  Vec3 omega_radps = Vec3::Zero();
  Vec3 accel_earth_mps2 = Vec3::Zero();
  std::vector<CameraReport> cameras;
};

/// Builds `n` capsule samples from a motion function of the sample index.
inline RunData synthesize(const SyntheticWorld& w, std::size_t n,
                          const std::function<MotionSample(std::size_t)>& motion) {
  RunData run;
  run.sample_period_s = w.sample_period_s;
  run.capsule_timer_hz = w.timer_hz;
  std::mt19937 rng(w.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const ImuScale& sc = run.imu_scale;
  const Vec3 field = earth_field_uT(w);
  const Vec3 up(0, 0, w.gravity_mps2);
  for (std::size_t i = 0; i < n; ++i) {
    const MotionSample m = motion(i);
    CapsuleSample s;
    s.t_s = static_cast<double>(i) * w.sample_period_s;
    s.timer = static_cast<std::uint16_t>(
        static_cast<std::uint64_t>(std::llround(s.t_s * w.timer_hz)) & 0xFFFFu);
    s.cameras = m.cameras;
    const Vec3 f = method1::rotate_inverse(m.q, up + m.accel_earth_mps2);
    const Vec3 b = w.mag_distortion * method1::rotate_inverse(m.q, field) + w.mag_offset_uT;
    const Vec3 g = m.omega_radps + w.gyro_bias_dps * (std::numbers::pi / 180.0);
    for (int k = 0; k < 3; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      s.accel[ku] = to_code((f[k] + w.accel_noise_mps2 * gauss(rng)) / sc.accel_mps2_per_lsb);
      s.gyro[ku] = to_code((g[k] + w.gyro_noise_dps * (std::numbers::pi / 180.0) * gauss(rng)) / sc.gyro_radps_per_lsb);
      s.mag[ku] = to_code((b[k] + w.mag_noise_uT * gauss(rng)) * 1e-6 / sc.mag_T_per_lsb);
    }
    run.capsule.push_back(s);
  }
  return run;
}

/// Angle between two unit vectors, deg.
inline double angle_deg(const Vec3& a, const Vec3& b) {
  const double c = std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

/// Angle of the rotation between two attitudes, deg.
inline double attitude_error_deg(const method1::Quaternion& a, const method1::Quaternion& b) {
  const double d = std::abs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z);
  return 2.0 * std::acos(std::min(1.0, d)) * 180.0 / std::numbers::pi;
}

}  // namespace wf::golden::test
