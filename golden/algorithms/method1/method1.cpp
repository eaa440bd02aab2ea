// Method 1 pipeline: calibration (eq 3.3), AHRS, heading (eq 3.4), odometry (eq 3.5, 3.6).
#include "golden/algorithms/method1/method1.hpp"

#include "golden/algorithms/method1/hardware_ahrs.hpp"
#include "golden/algorithms/method1/heading.hpp"
#include "golden/algorithms/method1/madgwick.hpp"
#include "golden/algorithms/method1/odometry.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wf::golden::method1 {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kUtPerT = 1e6;
constexpr double kMPerCm = 0.01;
constexpr double kMPerMm = 0.001;

/// Still-start test: accel std below this, m/s^2 (MPU-9250 noise at 20 Hz bandwidth is about 0.013).
constexpr double kStillAccelStd_mps2 = 0.1;
/// Still-start test: mag std below this, uT (AK8963 noise about 0.6; a 0.1 rad/s turn moves a 25 uT
/// horizontal field by several uT in 1.5 s).
constexpr double kStillMagStd_uT = 1.5;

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
  // One LSB below full scale counts as clipped (the sensor saturates at its last code).
  const double mag_clip_uT = config.capsule.mag_full_scale_uT - scale.mag_T_per_lsb * kUtPerT;
  const Vec3 gyro_bias_radps = to_vec(cal.imu_gyro_bias_dps) * kDegToRad;
  Eigen::Matrix3d Sa;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      Sa(r, c) = cal.imu_accel_s[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  const Vec3 accel_b = to_vec(cal.imu_accel_b_mps2);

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
    r.accel_mps2 = Sa * (Vec3(s.accel[0], s.accel[1], s.accel[2]) * scale.accel_mps2_per_lsb) + accel_b;
    const Vec3 raw_uT = Vec3(s.mag[0], s.mag[1], s.mag[2]) * (scale.mag_T_per_lsb * kUtPerT);
    // A clipped axis (the Method 2 capsule's own magnet does this) makes the direction meaningless:
    // report no reading, and the AHRS runs on gyro and accelerometer.
    const bool clipped = raw_uT.cwiseAbs().maxCoeff() >= mag_clip_uT;
    r.mag_uT = clipped ? Vec3::Zero() : Vec3(S * raw_uT + b_uT);  // eq 3.3
  }
  return out;
}

Vec3 still_start_gyro_bias(const std::vector<ImuReading>& readings, double window_s, double max_std_radps) {
  constexpr std::size_t kMinSamples = 10;
  if (readings.empty() || !(window_s > 0.0)) return Vec3::Zero();
  const double t0 = readings.front().t_s;
  Vec3 sum = Vec3::Zero(), sum_sq = Vec3::Zero();
  Vec3 a_sum = Vec3::Zero(), a_sq = Vec3::Zero(), m_sum = Vec3::Zero(), m_sq = Vec3::Zero();
  std::size_t n = 0;
  for (const auto& r : readings) {
    if (r.t_s - t0 > window_s) break;
    sum += r.gyro_radps;
    sum_sq += r.gyro_radps.cwiseProduct(r.gyro_radps);
    a_sum += r.accel_mps2;
    a_sq += r.accel_mps2.cwiseProduct(r.accel_mps2);
    m_sum += r.mag_uT;
    m_sq += r.mag_uT.cwiseProduct(r.mag_uT);
    ++n;
  }
  if (n < kMinSamples) return Vec3::Zero();
  const double inv_n = 1.0 / static_cast<double>(n);
  auto max_var = [inv_n](const Vec3& s, const Vec3& sq) {
    const Vec3 mean = s * inv_n;
    return (sq * inv_n - mean.cwiseProduct(mean)).cwiseMax(0.0).maxCoeff();
  };
  // A steady rotation has a steady gyro too: the attitude must also be still (accel and mag steady).
  if (max_var(sum, sum_sq) > max_std_radps * max_std_radps) return Vec3::Zero();
  if (max_var(a_sum, a_sq) > kStillAccelStd_mps2 * kStillAccelStd_mps2) return Vec3::Zero();
  if (max_var(m_sum, m_sq) > kStillMagStd_uT * kStillMagStd_uT) return Vec3::Zero();
  return sum * inv_n;
}

std::vector<Method1Sample> run_method1(const RunData& run, const Config& config, AhrsKind kind) {
  std::vector<ImuReading> readings = calibrated_readings(run, config);
  // Host pre-step: a still start reveals what is left of the gyro bias after calibration (the
  // MPU-9250's zero-rate offset is up to +-5 deg/s; the AHRS feedback alone would leave bias/gain rad
  // of attitude error). The whole record is corrected; a causal chip would hold the filter that long.
  const Vec3 bias = still_start_gyro_bias(readings, config.ahrs.gyro_bias_still_s,
                                          config.ahrs.gyro_bias_still_max_std_dps * kDegToRad);
  for (auto& r : readings) r.gyro_radps -= bias;
  std::vector<const CapsuleSample*> delivered;
  delivered.reserve(readings.size());
  for (const auto& s : run.capsule)
    if (s.delivered) delivered.push_back(&s);

  const Vec3 axis = to_vec(config.capsule.imu_long_axis).normalized();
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
    o.heading = h;                     // AHRS earth frame for now
    o.p_m = odometry.position();
  }
  // Output frame: [odometry] frame_yaw_deg, or the yaw that points the heading at the end of the
  // start-up ramp along start_heading (horizontal parts), for runs with no usable magnetometer.
  Quaternion frame = axis_angle(Vec3::UnitZ(), config.odometry.frame_yaw_deg * kDegToRad);
  const Vec3 want = to_vec(config.odometry.start_heading);
  if (want.head<2>().squaredNorm() > 0.0 && !out.empty()) {
    std::size_t k = 0;
    while (k + 1 < out.size() && out[k].t_s - out.front().t_s < config.ahrs.initialisation_period_s) ++k;
    const Vec3& h = out[k].heading;
    if (h.head<2>().squaredNorm() > 0.0) {
      const double yaw = std::atan2(want.y(), want.x()) - std::atan2(h.y(), h.x());
      frame = axis_angle(Vec3::UnitZ(), yaw);
    }
  }
  for (auto& o : out) {
    o.heading = rotate(frame, o.heading);
    o.p_m = start_m + rotate(frame, o.p_m);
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
