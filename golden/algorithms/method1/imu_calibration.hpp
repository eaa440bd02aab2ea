#pragma once
// The host's IMU calibration for Method 1: what is subtracted and multiplied before the attitude filter
// (eq 3.3 for the magnetometer), resolved once per run. The float pipeline applies it to every reading;
// the chip driver (host/chip_driver) writes the same values into the chip's calibration registers. One
// derivation for both, so the two arithmetics start from the same numbers (docs/method1.md,
// "Host steps and chip steps").
#include "golden/algorithms/method1/vector_ops.hpp"
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"

#include <limits>
#include <vector>

namespace wf::golden::method1 {

/// Calibration of one run's IMU, SI units (corrected = S * raw + b per sensor; the gyroscope
/// s * (raw - bias), per axis).
struct ImuCalibration {
  Eigen::Matrix3d accel_s = Eigen::Matrix3d::Identity();  ///< accelerometer matrix, unitless
  Vec3 accel_b_mps2 = Vec3::Zero();                       ///< accelerometer bias, added, m/s^2
  Vec3 gyro_bias_radps = Vec3::Zero();                    ///< gyroscope bias, subtracted, rad/s
  Vec3 gyro_scale = Vec3::Ones();                         ///< per-axis multiplier after the bias, unitless
  Eigen::Matrix3d mag_s = Eigen::Matrix3d::Identity();    ///< soft-iron matrix S of eq 3.3, unitless
  Vec3 mag_b_uT = Vec3::Zero();                           ///< hard-iron bias b of eq 3.3, added, uT
  /// A magnetometer sample with |raw code| >= this on any axis is clipped and carries no direction
  /// (the Method 2 capsule's own magnet saturates its IMU magnetometer), LSB.
  int mag_clip_code = std::numeric_limits<int>::max();
};

/// One capsule sample in SI units after calibration.
struct ImuReading {
  double t_s = 0.0;                ///< sample time from the timer, s
  double dt_s = 0.0;               ///< time since the previous delivered sample, s
  Vec3 gyro_radps = Vec3::Zero();  ///< rad/s, bias removed, scale applied
  Vec3 accel_mps2 = Vec3::Zero();  ///< m/s^2
  Vec3 mag_uT = Vec3::Zero();      ///< uT, S * raw + b (eq 3.3); zero when clipped
};

/// Smallest |raw code| the magnetometer reports only when clipped: one LSB below full scale counts as
/// clipped (the sensor saturates at its last code), LSB. Throws std::invalid_argument for a scale or full
/// scale that is not positive and finite.
int mag_clip_code(const Config& config, const ImuScale& scale);

/// The calibration the configuration states ([calibration] and [capsule] mag_full_scale_uT).
ImuCalibration configured_calibration(const Config& config, const ImuScale& scale);

/// The calibration the host uses for this run: the configured one, plus the residual gyro bias of a
/// still start ([ahrs] gyro_bias_still_s). Non-causal (it looks at the first seconds of the record), so
/// it runs on the host, before the chip is programmed, for both arithmetics.
ImuCalibration host_calibration(const RunData& run, const Config& config);

/// Sample times (s) of the capsule samples from the 16-bit timer, unwrapped, at `timer_hz`
/// (thesis columns A, B). The first sample is at 0 s.
std::vector<double> times_from_timer(const std::vector<CapsuleSample>& capsule, double timer_hz);

/// Times (s) of the delivered capsule samples on the capsule timer, from the first one's time.
std::vector<double> delivered_times(const RunData& run);

/// Raw codes -> calibrated SI readings for the delivered samples (the host never sees lost frames).
std::vector<ImuReading> calibrated_readings(const RunData& run, const Config& config, const ImuCalibration& cal);

/// Residual gyro bias from a still start: the mean gyro of the readings in the first `window_s`
/// seconds when every gyro axis' standard deviation there is below `max_std_radps` and accel and mag
/// are steady too; zero otherwise (and with fewer than 10 readings). rad/s.
Vec3 still_start_gyro_bias(const std::vector<ImuReading>& readings, double window_s, double max_std_radps);

}  // namespace wf::golden::method1
