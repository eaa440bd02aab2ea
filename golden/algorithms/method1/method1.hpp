#pragma once
// Method 1 end to end (chapters 3-4): capsule samples -> calibrated IMU -> AHRS -> heading ->
// camera odometry -> track. Output frame: the AHRS earth frame (x magnetic north, y west, z up) turned
// by [odometry] frame_yaw_deg about z, starting at [odometry] start_position_mm.
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"
#include "golden/algorithms/method1/vector_ops.hpp"

#include <string>
#include <vector>

namespace wf::golden::method1 {

/// Which attitude filter drives the heading.
enum class AhrsKind { hardware, madgwick };

/// "hardware" / "madgwick" -> AhrsKind (throws std::invalid_argument otherwise).
AhrsKind parse_ahrs_kind(const std::string& name);

/// One capsule sample in SI units after calibration.
struct ImuReading {
  double t_s = 0.0;            ///< sample time from the timer, s
  double dt_s = 0.0;           ///< time since the previous delivered sample, s
  Vec3 gyro_radps = Vec3::Zero();  ///< rad/s, bias removed
  Vec3 accel_mps2 = Vec3::Zero();  ///< m/s^2
  Vec3 mag_uT = Vec3::Zero();      ///< uT, S * raw + b (eq 3.3)
};

/// Sample times (s) of the capsule samples from the 16-bit timer, unwrapped, at `timer_hz`
/// (thesis columns A, B). The first sample is at 0 s.
std::vector<double> times_from_timer(const std::vector<CapsuleSample>& capsule, double timer_hz);

/// Raw codes -> calibrated SI readings for the delivered samples (the host never sees lost frames).
std::vector<ImuReading> calibrated_readings(const RunData& run, const Config& config);

/// Residual gyro bias from a still start: the mean gyro of the readings in the first `window_s`
/// seconds when every gyro axis' standard deviation there is below `max_std_radps` and accel and mag
/// are steady too; zero otherwise (and with fewer than 10 readings). rad/s.
Vec3 still_start_gyro_bias(const std::vector<ImuReading>& readings, double window_s, double max_std_radps);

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
};

/// Runs Method 1 with the given filter over the run's capsule samples.
std::vector<Method1Sample> run_method1(const RunData& run, const Config& config, AhrsKind ahrs);

/// The track of run_method1 as TrackSamples.
std::vector<TrackSample> to_track(const std::vector<Method1Sample>& samples);

/// Camera count scale from the configuration: dx_coef (cm per count) in m per count.
double metres_per_count(const Config& config);

}  // namespace wf::golden::method1
