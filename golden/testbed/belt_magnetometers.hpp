#pragma once
// The belt's three-axis magnetometers (LIS3MDL-like): exact cylinder-magnet field plus the ambient
// field, per-sensor position error, axis misalignment and gain error, noise, full-scale saturation and
// quantization to the LSB. Readings are in each sensor's own axes, T.
#include "golden/common/records/samples.hpp"
#include "golden/testbed/ambient_field.hpp"
#include "golden/testbed/magnet_field.hpp"
#include "golden/testbed/rigid_motion.hpp"
#include "golden/testbed/rng.hpp"

#include <vector>

namespace wf::golden {

/// The thesis's sensor coordinates (Fig 5.12 MAG_SESNOR_COORD, converted from cm to m), belt frame.
std::vector<Vec3> thesis_belt_positions_m();

/// Settings of the belt magnetometers ([sensors.belt]).
struct BeltMagnetometerSettings {
  std::vector<Vec3> positions_m = thesis_belt_positions_m();  ///< nominal positions, belt frame
  double noise_rms_T = 0.32e-6;        ///< LIS3MDL RMS noise, ultra-high-performance mode (3.2 mgauss)
  double lsb_T = 1e-4 / 1711.0;        ///< LIS3MDL at +-16 gauss: 1711 LSB/gauss
  double full_scale_T = 1.6e-3;        ///< +-16 gauss
  double position_error_m = 1e-3;      ///< RMS per axis of where each sensor really is
  double misalignment_rad = 0.0175;    ///< RMS per axis of each sensor's axis rotation (1 deg)
  double gain_error = 0.01;            ///< RMS of each axis's relative gain error
  double offset_rms_T = 0.0;           ///< RMS of the zero-field offset left after offset cancellation
};

/// The belt magnetometer array with its per-sensor errors drawn once per run.
class BeltMagnetometers {
 public:
  /// Draws the position, axis and gain errors from `rng`.
  BeltMagnetometers(const BeltMagnetometerSettings& settings, Rng& rng);
  /// Number of sensors.
  std::size_t size() const { return actual_positions_.size(); }
  /// Fills `out` with one reading per sensor (T, sensor axes). `magnet_pos_belt` and `axis_belt`
  /// give the magnet in the belt frame (ignored when `magnet` is null); `belt_pose` maps belt -> body.
  void measure(const CylinderMagnet* magnet, const Vec3& magnet_pos_belt, const Vec3& axis_belt,
               const Rigid& belt_pose, const AmbientField& ambient, double t, Rng& noise,
               std::vector<Vec3>& out) const;
  /// Where sensor i really is (belt frame, with its position error), m.
  const Vec3& actual_position(std::size_t i) const { return actual_positions_[i]; }
  /// Noise-free, unquantized reading of sensor i for field b (belt frame), T.
  Vec3 ideal_reading(std::size_t i, const Vec3& b_belt) const { return response_[i] * b_belt + offsets_[i]; }

 private:
  BeltMagnetometerSettings s_;
  std::vector<Vec3> actual_positions_;
  std::vector<Eigen::Matrix3d> response_;  // gain * misalignment
  std::vector<Vec3> offsets_;
};

/// Saturates to +-full_scale and rounds to the nearest multiple of lsb (both > 0).
double quantize(double value, double lsb, double full_scale);

}  // namespace wf::golden
