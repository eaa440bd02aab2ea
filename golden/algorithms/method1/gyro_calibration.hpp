#pragma once
// Gyroscope calibration beyond the bias: the per-axis scale (the MPU-9250's sensitivity tolerance is
// ±3 %), fitted on a rotation record against the attitude the accelerometer and magnetometer give
// (docs/method1.md, "Gyroscope scale"). A scale error turns into a heading error proportional to the yaw
// turned, which no amount of magnetometer feedback removes while the field is unusable.
#include "golden/algorithms/method1/imu_calibration.hpp"

#include <vector>

namespace wf::golden::method1 {

/// Settings of the gyroscope scale fit.
struct GyroScaleFitSettings {
  int iterations = 8;              ///< Gauss-Newton iterations (the problem is nearly linear: 3-4 suffice)
  double min_rotation_deg = 360.0;  ///< least total angle turned for a scale to be observable, deg
  int stride = 1;                  ///< compare with the reference attitude every stride-th reading (1 = all)
};

/// Result of the gyroscope scale fit.
struct GyroScaleFit {
  Vec3 scale = Vec3::Ones();           ///< per-axis multiplier on the bias-corrected gyro, unitless
  Vec3 residual_bias_radps = Vec3::Zero();  ///< bias left after the calibration's own, fitted alongside, rad/s
  double rms_tilt_residual_deg = 0.0;  ///< RMS horizontal component (tilt) of integrated vs reference attitude, deg
  double rms_yaw_residual_deg = 0.0;   ///< RMS vertical component (yaw) of the same, deg
  double rotation_deg = 0.0;           ///< total angle the gyro integrated over the record, deg
  int compared = 0;                    ///< readings compared with the reference attitude
  bool ok = false;                     ///< false: too little rotation, too few readings, or no reference
};

/// Fits the per-axis gyro scale s and a residual bias b so that integrating s (gyro - b) from a fitted
/// start attitude follows the TRIAD attitude (accelerometer up, magnetometer field) of the readings: nine
/// parameters (s, b, the start attitude's rotation vector), Gauss-Newton with a forward-difference
/// Jacobian, residuals the rotation vectors between the two attitudes in earth axes, the tilt and the yaw
/// components each weighted by the inverse of their spread (iteratively reweighted: the reference's yaw,
/// from the horizontal field, is an order of magnitude noisier than its tilt). The readings must carry a usable
/// field (no magnet in the capsule) and turn about every axis (the calibration rotation scenario).
GyroScaleFit fit_gyro_scale(const std::vector<ImuReading>& readings, const GyroScaleFitSettings& settings = {});

/// `wcefuse calibrate`'s gyro step: fits the scale on the run's readings calibrated by `cal` (its gyro scale
/// taken as 1) and, when the fit is ok, stores the scale in `cal.imu_gyro_scale` and adds the residual bias
/// fitted alongside to `cal.imu_gyro_bias_dps` (corrected = s (raw - bias)). Returns the fit either way.
GyroScaleFit calibrate_gyro_scale(const RunData& run, const Config& config, CalibrationConfig& cal,
                                  const GyroScaleFitSettings& settings = {});

}  // namespace wf::golden::method1
