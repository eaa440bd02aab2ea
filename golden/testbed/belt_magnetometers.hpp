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
  /// Output data rate of each free-running sensor, Hz: a read returns its latest conversion, which is
  /// uniformly 0 … 1/odr_hz old, independently per sensor and read (0: converted at the read instant).
  double odr_hz = 0.0;
  /// Time between reading two consecutive sensors of one scan over the shared bus, s: sensor i is read
  /// (n − 1 − i)·read_interval_s before the belt sample is complete (0: all at once).
  double read_interval_s = 0.0;
  /// Time from the end of a scan to the host's time stamp on it (the belt's serial frame, its buffering),
  /// s: every sensor's reading is this much older than the belt sample's time (0: stamped at the scan).
  double transfer_latency_s = 0.0;
};

/// The magnet as the belt sees it at one belt sample, with its rates for the sensors' own instants.
struct MagnetView {
  const CylinderMagnet* magnet = nullptr;  ///< null: no magnet
  Vec3 position_m = Vec3::Zero();           ///< magnet centre, belt frame, m
  Vec3 axis = Vec3::UnitX();                ///< magnetization axis, belt frame (unit)
  Vec3 velocity_mps = Vec3::Zero();         ///< d position / dt, belt frame, m/s
  Vec3 axis_rate_per_s = Vec3::Zero();      ///< d axis / dt, belt frame, 1/s
};

/// The belt magnetometer array with its per-sensor errors drawn once per run.
class BeltMagnetometers {
 public:
  /// Draws the position, axis and gain errors from `rng`.
  BeltMagnetometers(const BeltMagnetometerSettings& settings, Rng& rng);
  /// Number of sensors.
  std::size_t size() const { return actual_positions_.size(); }
  /// Fills `out` with one reading per sensor (T, sensor axes) for the belt sample completed at t (s).
  /// `belt_pose` maps belt -> body. Each sensor sees the magnet and the ambient field at its own instant
  /// (odr_hz, read_interval_s), the magnet moved linearly back from t by its rates.
  void measure(const MagnetView& magnet, const Rigid& belt_pose, const AmbientField& ambient, double t, Rng& noise,
               std::vector<Vec3>& out) const;
  /// Backwards-compatible form: a magnet at rest at `magnet_pos_belt` along `axis_belt` (null: none).
  void measure(const CylinderMagnet* magnet, const Vec3& magnet_pos_belt, const Vec3& axis_belt,
               const Rigid& belt_pose, const AmbientField& ambient, double t, Rng& noise,
               std::vector<Vec3>& out) const {
    measure(MagnetView{magnet, magnet_pos_belt, axis_belt, Vec3::Zero(), Vec3::Zero()}, belt_pose, ambient, t, noise,
            out);
  }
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
