// Gyroscope scale fit (golden/algorithms/method1/gyro_calibration.hpp).
#include "golden/algorithms/method1/gyro_calibration.hpp"

#include "golden/algorithms/method1/madgwick.hpp"
#include "golden/common/records/units.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>

namespace wf::golden::method1 {

namespace {

/// The fitted parameters: scale (3), residual bias (3, rad/s), start attitude correction (3, rad).
using Params = Eigen::Matrix<double, 9, 1>;
/// Stacked residual rotation vectors, rad.
using Residuals = Eigen::VectorXd;

/// Smallest number of reference attitudes for a fit of nine parameters with margin.
constexpr int kMinCompared = 30;
/// Forward-difference step of the Jacobian, in each parameter's unit.
constexpr double kJacobianStep = 1e-7;

/// One reading with a reference attitude: its index and the TRIAD attitude.
struct Reference {
  std::size_t index = 0;
  Quat q;
};

/// Rotation by the rotation vector v (angle |v|, rad).
Quat exp_rotation(const Vec3& v) {
  const double angle = v.norm();
  if (!(angle > 0.0)) return Quat::Identity();
  return Quat(Eigen::AngleAxisd(angle, v / angle));
}

/// Rotation vector of the unit quaternion e (the shorter way round), rad.
Vec3 log_rotation(Quat e) {
  if (e.w() < 0.0) e.coeffs() = -e.coeffs();
  const Vec3 v = e.vec();
  const double s = v.norm();
  if (!(s > 0.0)) return Vec3::Zero();
  return 2.0 * std::atan2(s, e.w()) * v / s;
}

Vec3 scale_of(const Params& p) { return p.segment<3>(0); }
Vec3 bias_of(const Params& p) { return p.segment<3>(3); }
Vec3 start_of(const Params& p) { return p.segment<3>(6); }

/// Weights of the residual components: the reference's tilt (from gravity) is much better than its
/// yaw (from the horizontal field), so the earth-vertical component gets its own weight.
struct Weights {
  double horizontal = 1.0;  ///< 1 / RMS of the north and west components, 1/rad
  double vertical = 1.0;    ///< 1 / RMS of the up component, 1/rad
};

/// Unweighted residuals: at every reference, the rotation vector in earth axes (north, west, up) from
/// the reference attitude to the one integrated from exp(start) q_start with the rate s (gyro - b)
/// (q' = q (0, w) / 2, the filters' kinematics).
Residuals residuals(const std::vector<ImuReading>& readings, const std::vector<Reference>& refs,
                    const Quat& q_start, const Params& p) {
  Residuals r(3 * static_cast<Eigen::Index>(refs.size()));
  const Vec3 s = scale_of(p), b = bias_of(p);
  Quat q = exp_rotation(start_of(p)) * q_start;
  std::size_t i = refs.front().index;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    for (; i < refs[k].index; ++i) {
      const ImuReading& next = readings[i + 1];
      const Vec3 rate = s.cwiseProduct(next.gyro_radps - b);
      q = (q * exp_rotation(rate * next.dt_s)).normalized();
    }
    r.segment<3>(3 * static_cast<Eigen::Index>(k)) = log_rotation(q * refs[k].q.conjugate());
  }
  return r;
}

/// The residuals with the weights applied.
Residuals weighted(Residuals r, const Weights& w) {
  for (Eigen::Index k = 0; k < r.size(); k += 3) {
    r.segment<2>(k) *= w.horizontal;
    r[k + 2] *= w.vertical;
  }
  return r;
}

/// Weights from the spread of each kind of component (iteratively reweighted least squares).
Weights weights_of(const Residuals& r) {
  double h2 = 0.0, v2 = 0.0;
  for (Eigen::Index k = 0; k < r.size(); k += 3) {
    h2 += r[k] * r[k] + r[k + 1] * r[k + 1];
    v2 += r[k + 2] * r[k + 2];
  }
  const double n = static_cast<double>(r.size() / 3);
  const double h_rms = std::sqrt(h2 / (2.0 * n)), v_rms = std::sqrt(v2 / n);
  if (!(h_rms > 0.0) || !(v_rms > 0.0)) return {};
  return {1.0 / h_rms, 1.0 / v_rms};
}

}  // namespace

GyroScaleFit fit_gyro_scale(const std::vector<ImuReading>& readings, const GyroScaleFitSettings& settings) {
  GyroScaleFit fit;
  std::vector<Reference> refs;
  const std::size_t stride = static_cast<std::size_t>(settings.stride > 0 ? settings.stride : 1);
  for (std::size_t i = 0; i < readings.size(); i += stride) {
    Quaternion q;
    if (attitude_from_vectors(readings[i].accel_mps2, readings[i].mag_uT, q)) refs.push_back({i, to_eigen(q)});
  }
  for (std::size_t i = refs.empty() ? 0 : refs.front().index + 1; !refs.empty() && i <= refs.back().index; ++i) {
    fit.rotation_deg += readings[i].gyro_radps.norm() * readings[i].dt_s * units::kRadToDeg;
  }
  fit.compared = static_cast<int>(refs.size());
  if (fit.compared < kMinCompared || fit.rotation_deg < settings.min_rotation_deg) return fit;

  const Quat q_start = refs.front().q;
  Params p = Params::Zero();
  p.segment<3>(0) = Vec3::Ones();
  Residuals r = residuals(readings, refs, q_start, p);
  for (int it = 0; it < settings.iterations; ++it) {
    const Weights w = weights_of(r);
    const Residuals rw = weighted(r, w);
    Eigen::MatrixXd jac(r.size(), Params::RowsAtCompileTime);
    for (int j = 0; j < Params::RowsAtCompileTime; ++j) {
      Params pj = p;
      pj[j] += kJacobianStep;
      jac.col(j) = (weighted(residuals(readings, refs, q_start, pj), w) - rw) / kJacobianStep;
    }
    const Eigen::LDLT<Eigen::Matrix<double, 9, 9>> normal(jac.transpose() * jac);
    if (normal.info() != Eigen::Success) return fit;
    const Params step = normal.solve(-(jac.transpose() * rw));
    if (!step.allFinite()) return fit;
    p += step;
    r = residuals(readings, refs, q_start, p);
  }
  fit.scale = scale_of(p);
  fit.residual_bias_radps = bias_of(p);
  const Weights spread = weights_of(r);
  fit.rms_tilt_residual_deg = units::kRadToDeg / spread.horizontal;
  fit.rms_yaw_residual_deg = units::kRadToDeg / spread.vertical;
  fit.ok = fit.scale.allFinite() && (fit.scale.array() > 0.0).all();
  return fit;
}

GyroScaleFit calibrate_gyro_scale(const RunData& run, const Config& config, CalibrationConfig& cal,
                                  const GyroScaleFitSettings& settings) {
  Config with_cal = config;
  with_cal.calibration = cal;
  with_cal.calibration.imu_gyro_scale = {1.0, 1.0, 1.0};
  const ImuCalibration unscaled = configured_calibration(with_cal, run.imu_scale);
  const GyroScaleFit fit = fit_gyro_scale(calibrated_readings(run, with_cal, unscaled), settings);
  if (fit.ok) {
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(i);
      cal.imu_gyro_scale[k] = fit.scale[i];
      cal.imu_gyro_bias_dps[k] += fit.residual_bias_radps[i] * units::kRadToDeg;
    }
  }
  return fit;
}

}  // namespace wf::golden::method1
