// Method 1 pipeline: host calibration (eq 3.3), AHRS, heading (eq 3.4), odometry (eq 3.5, 3.6), output
// frame. The host steps (imu_calibration, output_frame) are shared with the chip driver.
#include "golden/algorithms/method1/method1.hpp"

#include "golden/algorithms/method1/hardware_ahrs.hpp"
#include "golden/algorithms/method1/heading.hpp"
#include "golden/algorithms/method1/kalman_ahrs.hpp"
#include "golden/algorithms/method1/madgwick.hpp"
#include "golden/algorithms/method1/odometry.hpp"
#include "golden/algorithms/method1/output_frame.hpp"
#include "golden/common/records/units.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace wf::golden::method1 {
namespace {

Vec3 to_vec(const Triple& t) { return {t[0], t[1], t[2]}; }

}  // namespace

HardwareAhrsSettings hardware_ahrs_settings(const Config& c) {
  HardwareAhrsSettings s;
  s.gain = c.ahrs.gain;
  s.initial_gain = c.ahrs.initial_gain;
  s.initialisation_period_s = c.ahrs.initialisation_period_s;
  s.gyroscope_range_dps = c.ahrs.gyroscope_range_dps;
  s.acceleration_rejection_deg = c.ahrs.acceleration_rejection_deg;
  s.magnetic_rejection_deg = c.ahrs.magnetic_rejection_deg;
  s.recovery_trigger_period_s = c.ahrs.recovery_trigger_period_s;
  s.sample_period_s = c.capsule.sample_period_s;
  return s;
}

AhrsKind parse_ahrs_kind(const std::string& name) {
  if (name == "hardware") return AhrsKind::kHardware;
  if (name == "madgwick") return AhrsKind::kMadgwick;
  if (name == "kalman") return AhrsKind::kKalman;
  throw std::invalid_argument("unknown AHRS algorithm '" + name + "' (hardware, madgwick, kalman)");
}

double metres_per_count(const Config& config) { return config.fusion.dx_coef * units::kMPerCm; }

std::vector<Method1Sample> run_method1(const RunData& run, const Config& config, AhrsKind kind) {
  return run_method1(run, config, kind, host_calibration(run, config));
}

std::vector<Method1Sample> run_method1(const RunData& run, const Config& config, AhrsKind kind,
                                       const ImuCalibration& cal) {
  const std::vector<ImuReading> readings = calibrated_readings(run, config, cal);
  std::vector<const CapsuleSample*> delivered;
  delivered.reserve(readings.size());
  for (const auto& s : run.capsule)
    if (s.delivered) delivered.push_back(&s);

  const Vec3 axis = to_vec(config.capsule.imu_long_axis).normalized();
  const double m_per_count = metres_per_count(config);

  HardwareAhrs hardware(hardware_ahrs_settings(config));
  Madgwick madgwick(MadgwickSettings{config.ahrs.madgwick_beta});
  KalmanAhrs kalman(KalmanAhrsSettings{config.ahrs.kalman, config.ahrs.magnetic_rejection_deg,
                                       config.ahrs.recovery_trigger_period_s});
  if (kind == AhrsKind::kMadgwick && !readings.empty())
    madgwick.initialise(readings.front().accel_mps2, readings.front().mag_uT);
  if (kind == AhrsKind::kKalman && !readings.empty())
    kalman.initialise(readings.front().accel_mps2, readings.front().mag_uT);

  Odometry odometry(Vec3::Zero());
  std::vector<Method1Sample> out(readings.size());
  for (std::size_t i = 0; i < readings.size(); ++i) {
    const ImuReading& r = readings[i];
    Method1Sample& o = out[i];
    if (kind == AhrsKind::kHardware) {
      hardware.update(r.gyro_radps, r.accel_mps2, r.mag_uT, r.dt_s);
      o.q = hardware.quaternion();
      o.initialising = hardware.state().initialising;
      o.accelerometer_ignored = hardware.state().accelerometer_ignored;
      o.magnetometer_ignored = hardware.state().magnetometer_ignored;
      o.magnetometer_recovery = hardware.state().magnetometer_recovery;
    } else if (kind == AhrsKind::kMadgwick) {
      madgwick.update(r.gyro_radps, r.accel_mps2, r.mag_uT, r.dt_s);
      o.q = madgwick.quaternion();
    } else {
      kalman.update(r.gyro_radps, r.accel_mps2, r.mag_uT, r.dt_s);
      o.q = kalman.quaternion();
      o.magnetometer_ignored = kalman.state().magnetometer_rejected;
    }
    const Vec3 h = heading_from_quaternion(o.q, axis);  // eq 3.4 via R(q) a
    const CameraDisplacement d = combine_cameras(delivered[i]->cameras, config.odometry, m_per_count);
    odometry.step(d.d_mx_m, h);  // eq 3.5, 3.6
    o.t_s = r.t_s;
    o.d_mx_m = d.d_mx_m;
    o.cameras_in_contact = d.cameras_in_contact;
    o.heading = h;  // AHRS earth frame until the output frame is known
    o.p_m = odometry.position();
  }
  std::vector<double> t(out.size());
  std::vector<Vec3> h(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    t[i] = out[i].t_s;
    h[i] = out[i].heading;
  }
  const OutputFrame frame = output_frame(t, h, config);
  for (auto& o : out) {
    o.heading = frame.heading(o.heading);
    o.p_m = frame.position(o.p_m);
  }
  return out;
}

void MagneticRejectionCount::add(bool magnetometer_ignored, bool magnetometer_recovery) {
  ++samples;
  if (magnetometer_ignored) ++ignored;
  if (magnetometer_recovery) ++recovered;
  const bool fired = magnetometer_ignored || magnetometer_recovery;
  if (fired && !in_episode_) ++episodes;
  in_episode_ = fired;
}

MagneticRejectionCount count_magnetic_rejection(const std::vector<Method1Sample>& samples) {
  MagneticRejectionCount c;
  for (const auto& s : samples) c.add(s.magnetometer_ignored, s.magnetometer_recovery);
  return c;
}

std::string describe_magnetic_rejection(const MagneticRejectionCount& c, double sample_period_s) {
  return fmt::format(
      "AHRS magnetic rejection: magnetometer ignored in {} of {} samples ({:.2f} s), forced back by the "
      "recovery trigger in {} ({:.2f} s), {} episodes",
      c.ignored, c.samples, static_cast<double>(c.ignored) * sample_period_s, c.recovered,
      static_cast<double>(c.recovered) * sample_period_s, c.episodes);
}

std::vector<TrackSample> to_track(const std::vector<Method1Sample>& samples) {
  std::vector<TrackSample> track(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    track[i].t_s = samples[i].t_s;
    track[i].p_m = samples[i].p_m;
    track[i].heading = samples[i].heading;
  }
  return track;
}

}  // namespace wf::golden::method1
