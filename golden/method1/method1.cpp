// Method 1 pipeline: calibration (eq 3.3), AHRS, heading (eq 3.4), odometry (eq 3.5, 3.6).
#include "golden/method1/method1.hpp"

#include "golden/method1/hardware_ahrs.hpp"
#include "golden/method1/heading.hpp"
#include "golden/method1/madgwick.hpp"
#include "golden/method1/odometry.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wf::golden::method1 {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kUtPerT = 1e6;
constexpr double kMPerCm = 0.01;
constexpr double kMPerMm = 0.001;

Vec3 to_vec(const Triple& t) { return {t[0], t[1], t[2]}; }

HardwareAhrsSettings hardware_settings(const Config& c) {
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

}  // namespace

AhrsKind parse_ahrs_kind(const std::string& name) {
  if (name == "hardware") return AhrsKind::hardware;
  if (name == "madgwick") return AhrsKind::madgwick;
  throw std::invalid_argument("unknown AHRS algorithm '" + name + "' (hardware, madgwick)");
}

double metres_per_count(const Config& config) { return config.fusion.dx_coef * kMPerCm; }

std::vector<double> times_from_timer(const std::vector<CapsuleSample>& capsule, double timer_hz) {
  std::vector<double> t(capsule.size(), 0.0);
  double ticks = 0.0;
  for (std::size_t i = 1; i < capsule.size(); ++i) {
    // Unsigned 16-bit difference: correct across one wrap (gaps shorter than 65536 ticks).
    const auto step = static_cast<std::uint16_t>(capsule[i].timer - capsule[i - 1].timer);
    ticks += static_cast<double>(step);
    t[i] = ticks / timer_hz;
  }
  return t;
}

std::vector<ImuReading> calibrated_readings(const RunData& run, const Config& config) {
  const CalibrationSettings& cal = config.calibration;
  const ImuScale& scale = run.imu_scale;
  Eigen::Matrix3d S;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) S(r, c) = cal.imu_mag_s[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  const Vec3 b_uT = to_vec(cal.imu_mag_b_uT);
  const Vec3 gyro_bias_radps = to_vec(cal.imu_gyro_bias_dps) * kDegToRad;

  // The host sees only delivered frames; time runs on the capsule timer.
  std::vector<CapsuleSample> delivered;
  delivered.reserve(run.capsule.size());
  for (const auto& s : run.capsule)
    if (s.delivered) delivered.push_back(s);
  // Tick rate: the run's (meta.json, or the reader's option = [capsule] timer_hz for a bare capsule.csv).
  const std::vector<double> t = times_from_timer(delivered, run.capsule_timer_hz);
  // Timer time starts at the first delivered sample's bookkeeping time (0 for a capsule-only run).
  const double t0 = delivered.empty() ? 0.0 : delivered.front().t_s;

  std::vector<ImuReading> out(delivered.size());
  for (std::size_t i = 0; i < delivered.size(); ++i) {
    const CapsuleSample& s = delivered[i];
    ImuReading& r = out[i];
    r.t_s = t0 + t[i];
    r.dt_s = i == 0 ? config.capsule.sample_period_s : t[i] - t[i - 1];
    if (!(r.dt_s > 0.0)) r.dt_s = config.capsule.sample_period_s;  // repeated timer value
    r.gyro_radps = Vec3(s.gyro[0], s.gyro[1], s.gyro[2]) * scale.gyro_radps_per_lsb - gyro_bias_radps;
    r.accel_mps2 = Vec3(s.accel[0], s.accel[1], s.accel[2]) * scale.accel_mps2_per_lsb;
    const Vec3 raw_uT = Vec3(s.mag[0], s.mag[1], s.mag[2]) * (scale.mag_T_per_lsb * kUtPerT);
    r.mag_uT = S * raw_uT + b_uT;  // eq 3.3
  }
  return out;
}

std::vector<Method1Sample> run_method1(const RunData& run, const Config& config, AhrsKind kind) {
  const std::vector<ImuReading> readings = calibrated_readings(run, config);
  std::vector<const CapsuleSample*> delivered;
  delivered.reserve(readings.size());
  for (const auto& s : run.capsule)
    if (s.delivered) delivered.push_back(&s);

  const Vec3 axis = to_vec(config.capsule.imu_long_axis).normalized();
  const Quaternion frame = axis_angle(Vec3::UnitZ(), config.odometry.frame_yaw_deg * kDegToRad);
  const double m_per_count = metres_per_count(config);

  HardwareAhrs hardware(hardware_settings(config));
  Madgwick madgwick(MadgwickSettings{config.ahrs.madgwick_beta});
  if (kind == AhrsKind::madgwick && !readings.empty())
    madgwick.initialise(readings.front().accel_mps2, readings.front().mag_uT);

  Odometry odometry(Vec3::Zero());
  const Vec3 start_m = to_vec(config.odometry.start_position_mm) * kMPerMm;

  std::vector<Method1Sample> out(readings.size());
  for (std::size_t i = 0; i < readings.size(); ++i) {
    const ImuReading& r = readings[i];
    Method1Sample& o = out[i];
    if (kind == AhrsKind::hardware) {
      hardware.update(r.gyro_radps, r.accel_mps2, r.mag_uT, r.dt_s);
      o.q = hardware.quaternion();
      o.initialising = hardware.state().initialising;
      o.accelerometer_ignored = hardware.state().accelerometer_ignored;
      o.magnetometer_ignored = hardware.state().magnetometer_ignored;
    } else {
      madgwick.update(r.gyro_radps, r.accel_mps2, r.mag_uT, r.dt_s);
      o.q = madgwick.quaternion();
    }
    const Vec3 h = heading_from_quaternion(o.q, axis);  // eq 3.4 via R(q) a
    const CameraDisplacement d = combine_cameras(delivered[i]->cameras, config.odometry, m_per_count);
    odometry.step(d.d_mx_m, h);  // eq 3.5, 3.6
    o.t_s = r.t_s;
    o.d_mx_m = d.d_mx_m;
    o.cameras_in_contact = d.cameras_in_contact;
    o.heading = rotate(frame, h);
    o.p_m = start_m + rotate(frame, odometry.position());
  }
  return out;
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
