#pragma once
// Sensor calibration (eq 3.3, 5.10): corrected = S * raw + b.
//  - ellipsoid fit: hard- and soft-iron correction of a magnetometer from a rotation sweep;
//  - offset equalizer: per-sensor offsets of the belt from samples with no magnet near;
//  - gyroscope bias from a still stretch.
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"

#include <Eigen/Core>

#include <vector>

namespace wf::golden::method1 {

/// Result of an ellipsoid fit.
struct EllipsoidFit {
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();  ///< soft-iron correction (symmetric), unitless
  Vec3 b = Vec3::Zero();        ///< hard-iron correction, same unit as the samples (b = -S * centre)
  Vec3 centre = Vec3::Zero();   ///< ellipsoid centre (the raw hard-iron offset), sample units
  double radius = 0.0;          ///< |S (raw - centre)| of every corrected sample, sample units
  double rms_residual = 0.0;    ///< RMS of |corrected| - radius over the samples, sample units
  bool ok = false;              ///< false when the samples do not span an ellipsoid
};

/// Fits the ellipsoid (x - c)^T M (x - c) = 1 to the samples (algebraic least squares on normalised
/// data) and returns S = r M^(1/2), b = -S c. r is `field_magnitude` when > 0, otherwise the value that
/// keeps det(S) = 1 (the corrected field has the geometric-mean radius of the raw ellipsoid).
EllipsoidFit fit_ellipsoid(const std::vector<Vec3>& samples, double field_magnitude = 0.0);

/// Belt soft iron (eq 5.10) from a run that turns the belt through many orientations in a uniform field
/// (calib_rotation): an ellipsoid fit per sensor on all its samples, every S scaled so the corrected
/// magnitude is `field_uT` when > 0, otherwise the mean over the sensors of their own geometric-mean radii
/// (the sensors are equalized to their common mean gain). Sets cal.belt_mag_s and cal.belt_mag_b_uT and
/// returns true; leaves them empty and returns false when any sensor's samples do not span an ellipsoid
/// (a belt that was not turned). A rotation in a uniform field cannot see a sensor's axis misalignment,
/// only its gains and offset: S is symmetric. `fits` (optional) receives the per-sensor fits.
bool fit_belt_soft_iron(const std::vector<BeltSample>& belt, double field_uT, CalibrationConfig& cal,
                        std::vector<EllipsoidFit>* fits = nullptr);

/// The belt samples with the belt's [calibration] applied, what every Method 2 step reads: per sensor the
/// soft iron S·raw + b (belt_mag_s, belt_mag_b_uT; eq 5.10), then the offset equalizer (belt_offsets_uT),
/// each only when present; an all-zero reading (a dead sensor) stays zero. Throws std::invalid_argument
/// when the lists' sensor counts differ from each other or from the belt's.
std::vector<BeltSample> calibrated_belt(const std::vector<BeltSample>& belt, const CalibrationConfig& cal);

/// Offset equalizer of the belt: for each sensor, minus the mean of the first `count` samples (taken
/// with no magnet near), so every sensor reads zero there; in uT. Fewer samples: uses what there is.
std::vector<Triple> belt_offset_equalizer(const std::vector<BeltSample>& belt, std::size_t count = 50);

/// Gyro bias, deg/s: mean gyro of the first `seconds` of the capsule samples when that stretch is still
/// (every axis's standard deviation below `max_std_dps`); zero otherwise.
Triple gyro_bias_from_still_start(const std::vector<CapsuleSample>& capsule, const ImuScale& scale,
                                  double seconds = 1.0, double max_std_dps = 0.5);

/// Runs the calibrations on a run (the calib_rotation scenario: still first, then tumbling) and returns
/// the [calibration] section: magnetometer and accelerometer ellipsoid fits, gyro bias from the first
/// `still_s` seconds, belt offsets from the first 50 belt samples. `field_uT` > 0 fixes the corrected
/// magnetometer magnitude (see fit_ellipsoid); the accelerometer is scaled to `gravity_mps2`.
CalibrationConfig calibrate_run(const RunData& run, double field_uT, EllipsoidFit* fit_out = nullptr,
                                  double still_s = 5.0, double gravity_mps2 = 9.80665);

/// Reduces the accelerometer's fitted ellipsoid to what the chip applies (host/chip_driver: an offset only,
/// since only the specific force's direction reaches the AHRS): S = identity and the offset that centres
/// the ellipsoid, b = -centre = S^-1 b (m/s^2). A no-op for an identity S.
void accel_offset_only(CalibrationConfig& cal);

}  // namespace wf::golden::method1
