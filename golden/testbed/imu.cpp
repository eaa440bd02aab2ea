// MPU-9250 measurement model.
#include "golden/testbed/imu.hpp"
#include "golden/common/records/units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wf::golden {

std::int16_t to_int16_code(double value, double lsb) {
  const double code = std::round(value / lsb);
  const double lo = std::numeric_limits<std::int16_t>::min();
  const double hi = std::numeric_limits<std::int16_t>::max();
  return static_cast<std::int16_t>(std::clamp(code, lo, hi));
}

Eigen::Matrix3d thesis_imu_mounting() {
  Eigen::Matrix3d m;
  m << 0.0, -1.0, 0.0,  //
      0.0, 0.0, -1.0,   //
      1.0, 0.0, 0.0;
  return m;
}

namespace {
Vec3 normal3(Rng& rng, double sigma) { return Vec3(rng.normal(sigma), rng.normal(sigma), rng.normal(sigma)); }
constexpr double kInt16Span = 32768.0;  // codes per full scale
using units::kDegToRad;
}  // namespace

Imu::Imu(const ImuSettings& s, const Vec3& magnet_field_T, double sample_period_s, Rng& rng)
    : s_(s), dt_(sample_period_s) {
  scale_.accel_mps2_per_lsb = s.accel_full_scale_g * s.gravity_mps2 / kInt16Span;
  scale_.gyro_radps_per_lsb = s.gyro_full_scale_dps * kDegToRad / kInt16Span;
  scale_.mag_T_per_lsb = 0.15e-6;  // AK8963 16-bit output
  gyro_bias_ = normal3(rng, s.gyro_bias_rms);
  gyro_scale_ = Vec3::Ones() + normal3(rng, s.gyro_scale_error_rms);
  accel_bias_ = normal3(rng, s.accel_bias_rms);
  accel_scale_ = Vec3::Ones() + normal3(rng, s.accel_scale_error_rms);
  Eigen::Matrix3d soft = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      const double e = rng.normal(s.mag_soft_iron_rms);
      soft(i, j) += e;
      if (i != j) soft(j, i) += e;  // soft iron is symmetric
    }
  }
  soft_iron_ = soft;
  hard_iron_ = normal3(rng, s.mag_hard_iron_rms_T) + s.mounting * magnet_field_T;
}

void Imu::sample(const ImuInput& in, Rng& noise, std::array<std::int16_t, 3>& accel,
                 std::array<std::int16_t, 3>& gyro, std::array<std::int16_t, 3>& mag) {
  const double bw = std::sqrt(s_.bandwidth_hz);
  const Vec3 rate = s_.mounting * in.rate_rad_s;
  const Vec3 force = s_.mounting * in.specific_force_mps2;
  const Vec3 field = s_.mounting * in.field_T;
  const Vec3 w = gyro_scale_.cwiseProduct(rate) + gyro_bias_ + normal3(noise, s_.gyro_noise_density * bw);
  const Vec3 a = accel_scale_.cwiseProduct(force) + accel_bias_ +
                 normal3(noise, s_.accel_noise_density * bw);
  Vec3 m = soft_iron_ * field + hard_iron_ + normal3(noise, s_.mag_noise_rms_T);
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    accel[i] = to_int16_code(a[k], scale_.accel_mps2_per_lsb);
    gyro[i] = to_int16_code(w[k], scale_.gyro_radps_per_lsb);
    mag[i] = to_int16_code(std::clamp(m[k], -s_.mag_full_scale_T, s_.mag_full_scale_T), scale_.mag_T_per_lsb);
  }
  gyro_bias_ += normal3(noise, s_.gyro_bias_walk * std::sqrt(dt_));
}

}  // namespace wf::golden
