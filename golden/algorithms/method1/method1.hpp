#pragma once
// Method 1 end to end (chapters 3-4): capsule samples -> calibrated IMU -> AHRS -> heading ->
// camera odometry -> track. Output frame: the AHRS earth frame (x magnetic north, y west, z up) turned
// by [odometry] frame_yaw_deg about z, starting at [odometry] start_position_mm.
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"
#include "golden/algorithms/method1/hardware_ahrs.hpp"
#include "golden/algorithms/method1/imu_calibration.hpp"
#include "golden/algorithms/method1/vector_ops.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace wf::golden::method1 {

/// Which attitude filter drives the heading.
enum class AhrsKind { kHardware, kMadgwick, kKalman };

/// "hardware" / "madgwick" / "kalman" -> AhrsKind (throws std::invalid_argument otherwise).
AhrsKind parse_ahrs_kind(const std::string& name);

/// One output sample of Method 1, with the internals useful for evaluation and the fixed model.
struct Method1Sample {
  double t_s = 0.0;             ///< s (timer time)
  Vec3 p_m = Vec3::Zero();      ///< position, m, output frame
  Vec3 heading = Vec3::UnitX(); ///< unit heading, output frame
  Quaternion q;                 ///< attitude, sensor -> AHRS earth frame
  double d_mx_m = 0.0;          ///< D_mx of this sample, m
  int cameras_in_contact = 0;   ///< cameras used
  bool initialising = false;    ///< AHRS start-up ramp active (hardware AHRS)
  bool accelerometer_ignored = false;  ///< AHRS rejected the accelerometer this sample
  bool magnetometer_ignored = false;   ///< AHRS rejected the magnetometer this sample
  bool magnetometer_recovery = false;  ///< beyond the rejection angle but forced back (hardware AHRS)
};

/// How often the AHRS's magnetic rejection fired over a run, counted from each sample's flags as the chip's
/// live MagIgnored and MagRecovery flags give them (docs/method1.md, "Magnetic disturbances along the path").
struct MagneticRejectionCount {
  std::size_t samples = 0;    ///< AHRS updates counted
  std::size_t ignored = 0;    ///< magnetometer not used: west residual beyond the rejection angle, or no reading
  std::size_t recovered = 0;  ///< beyond the angle, but used because the recovery trigger forced it back
  std::size_t episodes = 0;   ///< runs of consecutive samples that were ignored or recovered
  /// Adds one sample's flags (after the start-up ramp; a sample in the ramp is never rejected).
  void add(bool magnetometer_ignored, bool magnetometer_recovery);

 private:
  bool in_episode_ = false;
};

/// The count of `samples`' flags.
MagneticRejectionCount count_magnetic_rejection(const std::vector<Method1Sample>& samples);

/// One line for `wcefuse localize`: "AHRS magnetic rejection: N of M samples ignored (x s), ...";
/// `sample_period_s` turns samples into seconds.
std::string describe_magnetic_rejection(const MagneticRejectionCount& count, double sample_period_s);

/// Runs Method 1 with the given filter over the run's capsule samples, calibrated by host_calibration().
std::vector<Method1Sample> run_method1(const RunData& run, const Config& config, AhrsKind ahrs);
/// Runs Method 1 with an explicit calibration (e.g. the values the chip's registers hold).
std::vector<Method1Sample> run_method1(const RunData& run, const Config& config, AhrsKind ahrs,
                                       const ImuCalibration& cal);

/// The hardware AHRS settings of the configuration ([ahrs], and [capsule] sample_period_s).
HardwareAhrsSettings hardware_ahrs_settings(const Config& config);

/// The track of run_method1 as TrackSamples.
std::vector<TrackSample> to_track(const std::vector<Method1Sample>& samples);

/// Camera count scale from the configuration: dx_coef (cm per count) in m per count.
double metres_per_count(const Config& config);

}  // namespace wf::golden::method1
