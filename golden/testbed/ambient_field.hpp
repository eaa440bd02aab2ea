#pragma once
// The magnetic field of the room without the capsule magnet: the geomagnetic field with a small
// spatial gradient, plus slowly varying interference (lifts, cars, equipment) as a sum of slow
// sinusoids with a spatial gradient of their own, plus local disturbances (magnetized steel near the
// path: a bed frame, a trolley, an instrument) as point dipoles fixed in the room. Body frame, T.
#include "golden/common/records/samples.hpp"
#include "golden/testbed/rng.hpp"

#include <vector>

namespace wf::golden {

/// A magnetized object fixed in the room, seen as a point dipole (`[[sensors.ambient.disturbance]]`).
struct FieldDisturbance {
  Vec3 position_m = Vec3::Zero();   ///< where the dipole sits, body frame, m
  Vec3 moment_Am2 = Vec3::Zero();   ///< its magnetic moment (induced plus remanent), body frame, A*m^2
};

/// Settings of the ambient field ([sensors.ambient]). Body frame: z up, x towards magnetic north.
struct AmbientFieldSettings {
  double intensity_T = 50e-6;          ///< geomagnetic total intensity (mid-latitude ≈ 50 uT)
  double inclination_rad = 1.0472;     ///< dip angle below horizontal (≈ 60 deg at mid-latitude)
  double declination_rad = 0.0;        ///< angle of magnetic north from body +x about +z
  double gradient_T_per_m = 1e-6;      ///< RMS of each gradient-tensor entry (indoor ≈ 1 uT/m)
  double interference_rms_T = 0.2e-6;  ///< RMS of the slowly varying interference per axis
  double interference_period_min_s = 5.0;   ///< shortest interference period
  double interference_period_max_s = 200.0; ///< longest interference period
  int interference_components = 6;     ///< number of sinusoids
  double interference_gradient_per_m = 2.0; ///< relative spatial change of the interference per m
  Vec3 reference_m{0.05, 0.05, 0.0};   ///< where the gradient is zero (belt centre), body frame
  /// RMS of the power-line field (motor drives, supplies of the lab bench), T; a sinusoid at mains_hz along
  /// one direction drawn per run. Sensors sampled at different instants see different phases of it, so the
  /// pairwise differences of eq 5.5 do not cancel it (0: none).
  double mains_rms_T = 0.0;
  double mains_hz = 50.0;              ///< power-line frequency, Hz (Europe 50)
  /// Local disturbances fixed in the room (docs/testbed.md, "Local disturbances"); none by default, and they
  /// draw nothing, so a scenario without them keeps every stream and every sample.
  std::vector<FieldDisturbance> disturbances;
};

/// The ambient field model with its random parts drawn once per run.
class AmbientField {
 public:
  /// Draws the gradient tensor and the interference components from `rng`.
  AmbientField(const AmbientFieldSettings& settings, Rng& rng);
  /// Field at body-frame point p (m) and time t (s), T.
  Vec3 at(const Vec3& p, double t) const;
  /// The uniform geomagnetic vector (no gradient, no interference), T.
  const Vec3& earth() const { return earth_; }
  /// The local disturbances' field alone at body-frame point p (m), T (zero without disturbances).
  Vec3 disturbance_at(const Vec3& p) const;

 private:
  struct Component {
    Vec3 amplitude;
    Vec3 gradient_dir;
    double omega;
    double phase;
  };
  AmbientFieldSettings s_;
  Vec3 earth_;
  Eigen::Matrix3d gradient_;
  std::vector<Component> components_;
  Vec3 mains_amplitude_ = Vec3::Zero();  // peak field of the power-line sinusoid, T
  double mains_phase_ = 0.0;
};

}  // namespace wf::golden
