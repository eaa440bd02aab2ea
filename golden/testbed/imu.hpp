#pragma once
// The capsule's MPU-9250: gyroscope (noise density, bias, bias random walk, scale error),
// accelerometer (noise density, bias, scale error) and AK8963 magnetometer (noise, hard and soft
// iron; the capsule's own magnet is a hard iron), each quantized to int16 at its full scale.
#include "golden/common/records/samples.hpp"
#include "golden/common/records/units.hpp"
#include "golden/testbed/rng.hpp"

#include <array>
#include <cstdint>

namespace wf::golden {

/// Rotation capsule frame -> IMU axes as mounted in the thesis capsule (Fig 3.13: at rest the
/// accelerometer reads -g on y; eq 3.4 takes the heading as R(q)*z): IMU x = -capsule y,
/// IMU y = -capsule z (down), IMU z = capsule x (the long axis).
Eigen::Matrix3d thesis_imu_mounting();

/// Settings of the IMU ([sensors.imu]). SI units.
struct ImuSettings {
  Eigen::Matrix3d mounting = thesis_imu_mounting();  ///< capsule frame -> IMU axes (v_imu = mounting * v_capsule)
  double accel_full_scale_g = 2.0;            ///< +-2, 4, 8 or 16 g
  double gyro_full_scale_dps = 250.0;         ///< +-250, 500, 1000 or 2000 deg/s
  double bandwidth_hz = 20.0;                 ///< DLPF noise bandwidth (DLPF_CFG = 4 at 50 Hz sampling)
  double gyro_noise_density = 0.01 * units::kDegToRad;  ///< rad/s/sqrt(Hz) (0.01 deg/s/sqrt(Hz))
  double gyro_bias_rms = 5.0 / 3.0 * 0.017453292519943295;  ///< rad/s; datasheet ZRO tolerance +-5 deg/s as 3 sigma
  double gyro_bias_walk = 0.0005 * 0.017453292519943295;    ///< rad/s/sqrt(s): bias random walk
  double gyro_scale_error_rms = 0.01;         ///< datasheet sensitivity tolerance +-3 % as 3 sigma
  double accel_noise_density = 300e-6 * 9.80665;  ///< m/s^2/sqrt(Hz) (300 ug/sqrt(Hz))
  double accel_bias_rms = 0.020 * 9.80665;    ///< m/s^2; zero-g offset +-60 mg as 3 sigma
  double accel_scale_error_rms = 0.01;        ///< +-3 % as 3 sigma
  double mag_noise_rms_T = 0.6e-6;            ///< AK8963 (not in the datasheet; ≈ 4 LSB assumed)
  double mag_full_scale_T = 4912e-6;          ///< AK8963 measurement range
  double mag_hard_iron_rms_T = 2e-6;          ///< board hard iron (battery, traces), per axis
  double mag_soft_iron_rms = 0.02;            ///< soft-iron matrix deviation from identity, per entry
  Vec3 mag_offset_from_magnet_m{0.012, 0.0, 0.0};  ///< AK8963 position relative to the magnet centre, capsule frame
  double gravity_mps2 = 9.80665;              ///< standard gravity; body frame gravity is -z
};

/// What the IMU sees at one instant, in the capsule frame (the IMU applies its mounting).
struct ImuInput {
  Vec3 specific_force_mps2 = Vec3::Zero();  ///< acceleration minus gravity
  Vec3 rate_rad_s = Vec3::Zero();           ///< angular rate
  Vec3 field_T = Vec3::Zero();              ///< ambient magnetic field (without the capsule magnet)
};

/// The IMU with its biases and iron distortions drawn once and its bias drift as state.
class Imu {
 public:
  /// Draws the biases, scale errors and iron distortions; `magnet_field_T` is the capsule magnet's
  /// field at the magnetometer in the capsule frame (zero without a magnet).
  Imu(const ImuSettings& settings, const Vec3& magnet_field_T, double sample_period_s, Rng& rng);
  /// One sample: raw int16 codes for accel, gyro and magnetometer. Advances the bias drift.
  void sample(const ImuInput& in, Rng& noise, std::array<std::int16_t, 3>& accel, std::array<std::int16_t, 3>& gyro,
              std::array<std::int16_t, 3>& mag);
  /// The scale of the raw codes at the configured full scales.
  const ImuScale& scale() const { return scale_; }
  /// The device's gyroscope sensitivity per IMU axis (reading = scale * rate + ...), unitless.
  const Vec3& gyro_scale() const { return gyro_scale_; }
  /// The total hard iron (board + magnet) in IMU axes, T.
  const Vec3& hard_iron() const { return hard_iron_; }

 private:
  ImuSettings s_;
  ImuScale scale_;
  double dt_;
  Vec3 gyro_bias_;
  Vec3 gyro_scale_;
  Vec3 accel_bias_;
  Vec3 accel_scale_;
  Eigen::Matrix3d soft_iron_;
  Vec3 hard_iron_;
};

/// Rounds value / lsb to the nearest int16 code, saturating at the int16 range.
std::int16_t to_int16_code(double value, double lsb);

}  // namespace wf::golden
