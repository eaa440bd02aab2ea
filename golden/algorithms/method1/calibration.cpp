// Ellipsoid fit, belt offset equalizer and gyro bias (eq 3.3, 5.10).
#include "golden/algorithms/method1/calibration.hpp"
#include "golden/common/records/units.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace wf::golden::method1 {
namespace {
/// Fewer delivered frames than this and calibrate_run() uses every frame of the run.
constexpr std::size_t kMinDeliveredForCalibration = 100;

/// Stores a successful fit as a calibration's matrix S and offset b (corrected = S * raw + b); a failed
/// fit leaves them as they are.
void store_fit(const EllipsoidFit& fit, Matrix3& s, Triple& b) {
  if (!fit.ok) return;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = fit.S(r, c);
  b = {fit.b.x(), fit.b.y(), fit.b.z()};
}
}  // namespace

EllipsoidFit fit_ellipsoid(const std::vector<Vec3>& samples, double field_magnitude) {
  EllipsoidFit fit;
  const std::size_t n = samples.size();
  if (n < 10) return fit;

  // Normalise the data (centre and scale) so the 10 quadric coefficients are well conditioned.
  Vec3 mean = Vec3::Zero();
  for (const auto& s : samples) mean += s;
  mean /= static_cast<double>(n);
  double spread = 0.0;
  for (const auto& s : samples) spread += (s - mean).squaredNorm();
  spread = std::sqrt(spread / static_cast<double>(n));
  if (!(spread > 0.0)) return fit;

  // Quadric a x^2 + b y^2 + c z^2 + 2d xy + 2e xz + 2f yz + 2g x + 2h y + 2i z + j = 0:
  // the coefficient vector minimising |D v| with |v| = 1 is the smallest eigenvector of D^T D.
  Eigen::Matrix<double, 10, 10> dtd = Eigen::Matrix<double, 10, 10>::Zero();
  for (const auto& s : samples) {
    const Vec3 p = (s - mean) / spread;
    Eigen::Matrix<double, 10, 1> row;
    row << p.x() * p.x(), p.y() * p.y(), p.z() * p.z(), 2 * p.x() * p.y(), 2 * p.x() * p.z(),
        2 * p.y() * p.z(), 2 * p.x(), 2 * p.y(), 2 * p.z(), 1.0;
    dtd += row * row.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 10, 10>> es(dtd);
  if (es.info() != Eigen::Success) return fit;
  Eigen::Matrix<double, 10, 1> v = es.eigenvectors().col(0);

  Eigen::Matrix3d A;
  A << v(0), v(3), v(4), v(3), v(1), v(5), v(4), v(5), v(2);
  Vec3 g(v(6), v(7), v(8));
  double j = v(9);
  if (A.trace() < 0) {  // sign of the eigenvector is arbitrary
    A = -A;
    g = -g;
    j = -j;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ea(A);
  if (ea.info() != Eigen::Success || ea.eigenvalues().minCoeff() <= 0.0) return fit;  // not an ellipsoid

  // Centre c = -A^-1 g; then (p - c)^T A (p - c) = c^T A c - j =: k, so M_norm = A / k.
  const Vec3 c = -A.ldlt().solve(g);
  const double k = c.dot(A * c) - j;
  if (!(k > 0.0)) return fit;
  const Eigen::Matrix3d M_norm = A / k;

  // Back to sample units: p = (x - mean)/spread  =>  M = M_norm / spread^2, centre = mean + spread c.
  const Eigen::Matrix3d M = M_norm / (spread * spread);
  fit.centre = mean + spread * c;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> em(M);
  const Eigen::Matrix3d sqrtM =
      em.eigenvectors() * em.eigenvalues().cwiseSqrt().asDiagonal() * em.eigenvectors().transpose();
  const double r = field_magnitude > 0.0 ? field_magnitude : 1.0 / std::cbrt(sqrtM.determinant());
  fit.S = r * sqrtM;
  fit.b = -fit.S * fit.centre;
  fit.radius = r;
  double sq = 0.0;
  for (const auto& s : samples) {
    const double e = (fit.S * s + fit.b).norm() - r;
    sq += e * e;
  }
  fit.rms_residual = std::sqrt(sq / static_cast<double>(n));
  fit.ok = std::isfinite(fit.rms_residual);
  return fit;
}

bool fit_belt_soft_iron(const std::vector<BeltSample>& belt, double field_uT, CalibrationConfig& cal,
                        std::vector<EllipsoidFit>* fits) {
  cal.belt_mag_s.clear();
  cal.belt_mag_b_uT.clear();
  if (fits) fits->clear();
  if (belt.empty()) return false;
  const std::size_t sensors = belt.front().b_T.size();
  std::vector<EllipsoidFit> fit(sensors);
  double radius_sum = 0.0;
  for (std::size_t k = 0; k < sensors; ++k) {
    std::vector<Vec3> cloud;
    cloud.reserve(belt.size());
    for (const auto& s : belt)
      if (k < s.b_T.size()) cloud.push_back(s.b_T[k] * units::kUtPerT);
    fit[k] = fit_ellipsoid(cloud);
    if (!fit[k].ok) return false;
    radius_sum += fit[k].radius;
  }
  const double radius = field_uT > 0.0 ? field_uT : radius_sum / static_cast<double>(sensors);
  for (auto& f : fit) {
    // S and b scale together (b = -S * centre): the corrected cloud keeps its centre at zero.
    const double g = radius / f.radius;
    f.S *= g;
    f.b *= g;
    f.radius = radius;
    f.rms_residual *= g;
    Matrix3 s{};
    Triple b{};
    store_fit(f, s, b);
    cal.belt_mag_s.push_back(s);
    cal.belt_mag_b_uT.push_back(b);
  }
  if (fits) *fits = std::move(fit);
  return true;
}

std::vector<BeltSample> calibrated_belt(const std::vector<BeltSample>& belt, const CalibrationConfig& cal) {
  std::vector<BeltSample> out = belt;
  const std::size_t soft = cal.belt_mag_s.size();
  const std::size_t offsets = cal.belt_offsets_uT.size();
  if (soft == 0 && offsets == 0) return out;
  if (cal.belt_mag_b_uT.size() != soft)
    throw std::invalid_argument("[calibration] belt_mag_s has " + std::to_string(soft) +
                                " entries but belt_mag_b_uT has " + std::to_string(cal.belt_mag_b_uT.size()));
  const std::size_t sensors = soft > 0 ? soft : offsets;
  if (soft > 0 && offsets > 0 && offsets != soft)
    throw std::invalid_argument("[calibration] belt_mag_s has " + std::to_string(soft) +
                                " entries but belt_offsets_uT has " + std::to_string(offsets));
  // Per sensor: corrected = S * raw + b + offset, in T (identity and zeros where a part is absent).
  std::vector<Eigen::Matrix3d> s(sensors, Eigen::Matrix3d::Identity());
  std::vector<Vec3> add_T(sensors, Vec3::Zero());
  for (std::size_t k = 0; k < sensors; ++k) {
    if (soft > 0) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) s[k](r, c) = cal.belt_mag_s[k][static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      const Triple& b = cal.belt_mag_b_uT[k];
      add_T[k] += units::kTPerUt * Vec3(b[0], b[1], b[2]);
    }
    if (offsets > 0) {
      const Triple& o = cal.belt_offsets_uT[k];
      add_T[k] += units::kTPerUt * Vec3(o[0], o[1], o[2]);
    }
  }
  for (auto& sample : out) {
    if (sample.b_T.size() != sensors)
      throw std::invalid_argument("[calibration] has " + std::to_string(sensors) + " belt sensors but the belt has " +
                                  std::to_string(sample.b_T.size()) + " magnetometers");
    for (std::size_t k = 0; k < sensors; ++k) {
      if (sample.b_T[k].isZero(0.0)) continue;  // a dead sensor stays recognizably dead
      sample.b_T[k] = s[k] * sample.b_T[k] + add_T[k];
    }
  }
  return out;
}

std::vector<Triple> belt_offset_equalizer(const std::vector<BeltSample>& belt, std::size_t count) {
  std::vector<Triple> out;
  const std::size_t n = std::min(count, belt.size());
  if (n == 0) return out;
  const std::size_t sensors = belt.front().b_T.size();
  std::vector<Vec3> sum(sensors, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < sensors && k < belt[i].b_T.size(); ++k) sum[k] += belt[i].b_T[k];
  for (const auto& s : sum) {
    const Vec3 mean_uT = s * (units::kUtPerT / static_cast<double>(n));
    out.push_back({-mean_uT.x(), -mean_uT.y(), -mean_uT.z()});
  }
  return out;
}

Triple gyro_bias_from_still_start(const std::vector<CapsuleSample>& capsule, const ImuScale& scale,
                                  double seconds, double max_std_dps) {
  if (capsule.empty()) return {0, 0, 0};
  const double t0 = capsule.front().t_s;
  Vec3 sum = Vec3::Zero();
  Vec3 sum_sq = Vec3::Zero();
  std::size_t n = 0;
  for (const auto& s : capsule) {
    if (s.t_s - t0 > seconds) break;
    const Vec3 g = Vec3(s.gyro[0], s.gyro[1], s.gyro[2]) * (scale.gyro_radps_per_lsb * units::kRadToDeg);
    sum += g;
    sum_sq += g.cwiseProduct(g);
    ++n;
  }
  if (n < 10) return {0, 0, 0};
  const Vec3 mean = sum / static_cast<double>(n);
  const Vec3 var = sum_sq / static_cast<double>(n) - mean.cwiseProduct(mean);
  if (var.maxCoeff() > max_std_dps * max_std_dps) return {0, 0, 0};
  return {mean.x(), mean.y(), mean.z()};
}

CalibrationConfig calibrate_run(const RunData& run, double field_uT, EllipsoidFit* fit_out, double still_s,
                                  double gravity_mps2) {
  CalibrationConfig cal;
  // A calibration needs only the shape of the data cloud, so frames marked lost are used too when
  // the link delivered too few (the samples are what the capsule measured either way).
  std::size_t delivered = 0;
  for (const auto& s : run.capsule) delivered += s.delivered ? 1 : 0;
  const bool use_all = delivered < kMinDeliveredForCalibration;
  // One sensor's readings of the samples used, scaled from raw LSB.
  const auto cloud = [&](std::array<std::int16_t, 3> CapsuleSample::*sensor, double scale) {
    std::vector<Vec3> out;
    out.reserve(run.capsule.size());
    for (const auto& s : run.capsule) {
      if (!s.delivered && !use_all) continue;
      const auto& raw = s.*sensor;
      out.push_back(Vec3(raw[0], raw[1], raw[2]) * scale);
    }
    return out;
  };
  const EllipsoidFit fit = fit_ellipsoid(cloud(&CapsuleSample::mag, run.imu_scale.mag_T_per_lsb * units::kUtPerT), field_uT);
  store_fit(fit, cal.imu_mag_s, cal.imu_mag_b_uT);
  // Accelerometer: the same fit on the specific force of the sweep (|f| = g while the rotation is slow).
  const EllipsoidFit afit = fit_ellipsoid(cloud(&CapsuleSample::accel, run.imu_scale.accel_mps2_per_lsb), gravity_mps2);
  store_fit(afit, cal.imu_accel_s, cal.imu_accel_b_mps2);
  cal.imu_gyro_bias_dps = gyro_bias_from_still_start(run.capsule, run.imu_scale, still_s);
  cal.belt_offsets_uT = belt_offset_equalizer(run.belt);
  if (fit_out) *fit_out = fit;
  return cal;
}

void accel_offset_only(CalibrationConfig& cal) {
  Eigen::Matrix3d s;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s(r, c) = cal.imu_accel_s[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  const Vec3 b(cal.imu_accel_b_mps2[0], cal.imu_accel_b_mps2[1], cal.imu_accel_b_mps2[2]);
  const Vec3 offset = s.inverse() * b;  // S (raw - centre) = S raw + b, so -centre = S^-1 b
  cal.imu_accel_s = CalibrationConfig{}.imu_accel_s;
  cal.imu_accel_b_mps2 = {offset.x(), offset.y(), offset.z()};
}

}  // namespace wf::golden::method1
