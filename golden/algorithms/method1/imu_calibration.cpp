// Host IMU calibration of Method 1: configured values, still-start gyro bias, clipped magnetometer.
#include "golden/algorithms/method1/imu_calibration.hpp"

#include "golden/common/records/units.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace wf::golden::method1 {
namespace {

using units::kDegToRad;
using units::kUtPerT;

/// Still-start test: accel std below this, m/s^2 (MPU-9250 noise at 20 Hz bandwidth is about 0.013).
constexpr double kStillAccelStd_mps2 = 0.1;
/// Still-start test: mag std below this, uT (AK8963 noise about 0.6; a 0.1 rad/s turn moves a 25 uT
/// horizontal field by several uT in 1.5 s).
constexpr double kStillMagStd_uT = 1.5;
/// Fewest readings in the still window for a bias estimate.
constexpr std::size_t kStillMinSamples = 10;

Vec3 to_vec(const Triple& t) { return {t[0], t[1], t[2]}; }

Eigen::Matrix3d to_mat(const Matrix3& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return out;
}

int max_abs_code(const std::array<std::int16_t, 3>& v) {
  int m = 0;
  for (const std::int16_t x : v) m = std::max(m, std::abs(static_cast<int>(x)));
  return m;
}

}  // namespace

int mag_clip_code(const Config& config, const ImuScale& scale) {
  const double lsb_uT = scale.mag_T_per_lsb * kUtPerT;
  const double codes = config.capsule.mag_full_scale_uT / lsb_uT;
  // A 16-bit sensor has at most 2^15 codes per sign; anything else is a broken scale.
  if (!(lsb_uT > 0.0) || !(codes >= 1.0 && codes <= std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument("magnetometer scale: [capsule] mag_full_scale_uT / (uT per LSB) must be a positive "
                                "code count, got " + std::to_string(codes));
  return static_cast<int>(std::ceil(codes - 1.0));
}

ImuCalibration configured_calibration(const Config& config, const ImuScale& scale) {
  const CalibrationConfig& c = config.calibration;
  ImuCalibration cal;
  cal.accel_s = to_mat(c.imu_accel_s);
  cal.accel_b_mps2 = to_vec(c.imu_accel_b_mps2);
  cal.gyro_bias_radps = to_vec(c.imu_gyro_bias_dps) * kDegToRad;
  cal.gyro_scale = to_vec(c.imu_gyro_scale);
  cal.mag_s = to_mat(c.imu_mag_s);
  cal.mag_b_uT = to_vec(c.imu_mag_b_uT);
  cal.mag_clip_code = mag_clip_code(config, scale);
  return cal;
}

ImuCalibration host_calibration(const RunData& run, const Config& config) {
  ImuCalibration cal = configured_calibration(config, run.imu_scale);
  // A still start reveals what is left of the gyro bias after calibration (the MPU-9250's zero-rate
  // offset is up to +-5 deg/s; the AHRS feedback alone would leave bias/gain rad of attitude error).
  const Vec3 residual = still_start_gyro_bias(calibrated_readings(run, config, cal), config.ahrs.gyro_bias_still_s,
                                              config.ahrs.gyro_bias_still_max_std_dps * kDegToRad);
  cal.gyro_bias_radps += residual.cwiseQuotient(cal.gyro_scale);  // measured after the scale
  return cal;
}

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

std::vector<double> delivered_times(const RunData& run) {
  // The host sees only delivered frames; time runs on the capsule timer.
  std::vector<CapsuleSample> delivered;
  delivered.reserve(run.capsule.size());
  for (const auto& s : run.capsule)
    if (s.delivered) delivered.push_back(s);
  // Tick rate: the run's (meta.json, or the reader's option = [capsule] timer_hz for a bare capsule.csv).
  std::vector<double> t = times_from_timer(delivered, run.capsule_timer_hz);
  // Timer time starts at the first delivered sample's bookkeeping time (0 for a capsule-only run).
  const double t0 = delivered.empty() ? 0.0 : delivered.front().t_s;
  for (double& ti : t) ti += t0;
  return t;
}

std::vector<ImuReading> calibrated_readings(const RunData& run, const Config& config, const ImuCalibration& cal) {
  const ImuScale& scale = run.imu_scale;
  const std::vector<double> t = delivered_times(run);
  std::vector<ImuReading> out;
  out.reserve(t.size());
  for (const CapsuleSample& s : run.capsule) {
    if (!s.delivered) continue;
    const std::size_t i = out.size();
    ImuReading& r = out.emplace_back();
    r.t_s = t[i];
    r.dt_s = i == 0 ? config.capsule.sample_period_s : t[i] - t[i - 1];
    if (!(r.dt_s > 0.0)) r.dt_s = config.capsule.sample_period_s;  // repeated timer value
    r.gyro_radps = cal.gyro_scale.cwiseProduct(Vec3(s.gyro[0], s.gyro[1], s.gyro[2]) * scale.gyro_radps_per_lsb -
                                               cal.gyro_bias_radps);
    r.accel_mps2 = cal.accel_s * (Vec3(s.accel[0], s.accel[1], s.accel[2]) * scale.accel_mps2_per_lsb) +
                   cal.accel_b_mps2;
    // A clipped axis makes the direction meaningless: report no reading, and the AHRS runs on gyro and
    // accelerometer.
    const bool clipped = max_abs_code(s.mag) >= cal.mag_clip_code;
    const Vec3 raw_uT = Vec3(s.mag[0], s.mag[1], s.mag[2]) * (scale.mag_T_per_lsb * kUtPerT);
    r.mag_uT = clipped ? Vec3::Zero() : Vec3(cal.mag_s * raw_uT + cal.mag_b_uT);  // eq 3.3
  }
  return out;
}

Vec3 still_start_gyro_bias(const std::vector<ImuReading>& readings, double window_s, double max_std_radps) {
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
  if (n < kStillMinSamples) return Vec3::Zero();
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

}  // namespace wf::golden::method1
