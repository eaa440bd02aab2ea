#pragma once
#include "golden/common/config/config.hpp"
#include "golden/common/records/units.hpp"
// Side-wall optical-flow cameras (YS8008B-like): wall contact per camera from the lumen and capsule
// diameters, counts = wall displacement / dx_coef with per-camera scale error and slip, sub-count
// accumulation inside the chip, clipping of each report to +-127 (counts above it are lost), dy from
// roll, tracking loss above a speed, and noise while out of contact.
#include "golden/common/records/samples.hpp"
#include "golden/testbed/rng.hpp"

#include <vector>

namespace wf::golden {

/// Settings of the cameras ([sensors.camera]).
struct CameraSettings {
  int count = 4;                     ///< cameras around the circumference (4 Method 1, 1 Method 2)
  double first_angle_rad = 0.0;      ///< angle of camera 0 from the capsule's -z (down) side, about +x
  double count_m = FusionConfig{}.dx_coef * units::kMPerCm;  ///< metres per count: the thesis's dx_coef (Fig 5.12)
  double scale_error_rms = 0.03;     ///< per-camera relative scale error (surface, focus), drawn once
  double scale_bias = 0.0;           ///< common relative scale error of all cameras
  double slip_mean = 0.01;           ///< mean fraction of the motion lost to slip on mucus
  double slip_rms = 0.01;            ///< per-report variation of the slip fraction
  double clip_counts = 127.0;        ///< int8 report limit; the rest of the motion is lost
  double max_speed_mps = 0.30;       ///< above this the image correlation fails and counts are lost
  double focus_gap_m = 1.0e-3;       ///< the wall must be closer than this to be tracked (soft tissue closes small gaps)
  double noise_counts_rms = 0.2;     ///< position noise while tracking, counts (white, does not drift)
  double out_of_contact_noise_counts_rms = 0.7;  ///< spurious counts from an out-of-focus view
  double squal_contact = 80.0;       ///< mean surface quality in contact (0..255)
  double squal_rms = 10.0;           ///< its variation
  /// Extra slip fraction per metre of wall that has passed the camera: mucus smears onto the window and
  /// lowers the contrast the flow correlation needs (0: a clean window for the whole run), 1/m.
  double slip_growth_per_m = 0.0;
  /// Wall carried along with the capsule at each start or reversal before it slides (tissue elasticity
  /// under the contact force), m; the camera sees no motion over it (0: the wall never sticks).
  double stick_m = 0.0;
  /// The same while the gut is contracted around the capsule (larger contact force), m.
  double squeeze_stick_m = 0.0;
};

/// Geometry and motion the cameras see during one report interval.
struct CameraInput {
  double axial_m = 0.0;          ///< capsule displacement along its axis relative to the wall
  double roll_rad = 0.0;         ///< change of roll since the last report
  double speed_mps = 0.0;        ///< capsule speed relative to the wall
  Vec3 down_capsule = -Vec3::UnitZ();  ///< gravity direction in the capsule frame (unit)
  bool squeezed = false;         ///< the gut is contracted around the capsule
  double capsule_diameter_m = 0.016;
  double lumen_diameter_m = 0.025;
};

/// The camera set with per-camera scale errors and sub-count accumulators.
class Cameras {
 public:
  /// Draws the per-camera scale errors from `rng`.
  Cameras(const CameraSettings& settings, Rng& rng);
  /// One report per camera for the last interval.
  void sample(const CameraInput& in, Rng& noise, std::vector<CameraReport>& out);
  /// True when camera i touched the wall in the last sample (for tests and diagnostics).
  bool in_contact(std::size_t i) const { return contact_[i]; }
  /// Unit outward direction of camera i in the capsule frame.
  Vec3 direction(std::size_t i) const;

 private:
  CameraSettings s_;
  std::vector<double> scale_;
  std::vector<double> acc_x_;
  std::vector<double> acc_y_;
  std::vector<double> last_noise_x_;
  std::vector<double> last_noise_y_;
  std::vector<bool> contact_;
  double travelled_m_ = 0.0;   // wall travelled past the cameras so far (window fouling)
  double stick_left_m_ = 0.0;  // motion still absorbed by the sticking wall in this move
  int last_direction_ = 0;     // sign of the last axial motion (0: at rest)
};

}  // namespace wf::golden
