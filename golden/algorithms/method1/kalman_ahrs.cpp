// The Kalman AHRS: predict with the gyro, correct the tilt with the accelerometer's quaternion (a linear
// measurement, H = I: the nonlinearity is in the descent, not in the filter), then correct yaw alone with the
// magnetometer (a one-state Kalman filter on the yaw angle).
#include "golden/algorithms/method1/kalman_ahrs.hpp"

#include "golden/algorithms/method1/madgwick.hpp"
#include "golden/common/records/units.hpp"

#include <Eigen/Cholesky>

#include <cmath>

namespace wf::golden::method1 {
namespace {

Eigen::Vector4d as_vector(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
Quaternion as_quaternion(const Eigen::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }

/// Omega(w) with q_dot = Omega q / 2 for q_dot = q * (0, w) / 2 (body rates).
Eigen::Matrix4d rate_matrix(const Vec3& w) {
  Eigen::Matrix4d m;
  m << 0.0, -w.x(), -w.y(), -w.z(),  //
      w.x(), 0.0, w.z(), -w.y(),     //
      w.y(), -w.z(), 0.0, w.x(),     //
      w.z(), w.y(), -w.x(), 0.0;
  return m;
}

/// Xi(q) with q * (0, v) = Xi v: how a body-rate error enters the quaternion.
Eigen::Matrix<double, 4, 3> rate_input_matrix(const Quaternion& q) {
  Eigen::Matrix<double, 4, 3> m;
  m << -q.x, -q.y, -q.z,  //
      q.w, -q.z, q.y,     //
      q.z, q.w, -q.x,     //
      -q.y, q.x, q.w;
  return m;
}

/// Rotation by angle (rad) about the earth's vertical, as a quaternion applied on the left.
Quaternion about_vertical(double angle_rad) { return {std::cos(0.5 * angle_rad), 0.0, 0.0, std::sin(0.5 * angle_rad)}; }

double squared(double x) { return x * x; }

}  // namespace

Quaternion accelerometer_quaternion(const Quaternion& start, const Vec3& accel_unit, double step, int iterations) {
  Quaternion q = start;
  GravityObjective at_q = gravity_objective(q, accel_unit);  // residual and gradient at q: one evaluation a step
  double cost = norm_squared(at_q.residual);
  for (int k = 0; k < iterations; ++k) {
    const Quaternion& g = at_q.gradient;
    const double gn = std::sqrt(g.w * g.w + g.x * g.x + g.y * g.y + g.z * g.z);
    if (!(gn > 0.0)) break;
    const double s = step / gn;
    const Quaternion next = normalised(Quaternion{q.w - s * g.w, q.x - s * g.x, q.y - s * g.y, q.z - s * g.z});
    GravityObjective at_next = gravity_objective(next, accel_unit);
    const double next_cost = norm_squared(at_next.residual);
    if (next_cost < cost) {
      q = next;
      at_q = at_next;
      cost = next_cost;
    } else {
      step *= 0.5;  // overshot the minimum: a shorter step next
    }
  }
  return q;
}

KalmanAhrs::KalmanAhrs(const KalmanAhrsSettings& settings) : settings_(settings) {
  const double sd = settings_.noise.initial_attitude_sd_deg * units::kDegToRad;
  state_.p = Eigen::Matrix4d::Identity() * squared(0.5 * sd);  // a small rotation by a moves q by a/2
  state_.yaw_variance_rad2 = squared(sd);
}

void KalmanAhrs::initialise(const Vec3& accel, const Vec3& mag) { start_attitude(accel, mag, state_.q); }

void KalmanAhrs::predict(const Vec3& gyro_radps, double dt_s) {
  // q- = Phi q, Phi = I + Omega dt / 2 (first-order quaternion kinematics); P- = Phi P Phi^T + Q with
  // Q = (dt/2)^2 Xi Sigma_g Xi^T: the gyro noise carried into the quaternion.
  const Eigen::Matrix4d phi = Eigen::Matrix4d::Identity() + 0.5 * dt_s * rate_matrix(gyro_radps);
  const double sg = settings_.noise.gyro_noise_dps * units::kDegToRad;
  const Eigen::Matrix<double, 4, 3> xi = rate_input_matrix(state_.q);
  const Eigen::Matrix4d q_noise = squared(0.5 * dt_s * sg) * xi * xi.transpose();
  state_.q = normalised(as_quaternion(phi * as_vector(state_.q)));
  state_.p = phi * state_.p * phi.transpose() + q_noise;
}

void KalmanAhrs::correct_tilt(const Vec3& accel, double step) {
  const Vec3 a = normalised(accel);
  state_.measured = accelerometer_quaternion(state_.q, a, step, settings_.noise.gd_iterations);
  // Measurement z = the computed quaternion, H = I, R = (tilt noise / 2)^2 I; the sign of z is chosen next
  // to the prediction (q and -q are the same attitude).
  Eigen::Vector4d z = as_vector(state_.measured);
  const Eigen::Vector4d x = as_vector(state_.q);
  if (z.dot(x) < 0.0) z = -z;
  const double r = squared(0.5 * settings_.noise.tilt_noise_deg * units::kDegToRad);
  const Eigen::Matrix4d s = state_.p + r * Eigen::Matrix4d::Identity();
  // K = P S^-1 with S symmetric positive definite: K^T = S^-1 P^T, one LDL^T solve instead of an inverse.
  const Eigen::Matrix4d k = s.ldlt().solve(state_.p.transpose()).transpose();
  state_.q = normalised(as_quaternion(x + k * (z - x)));
  state_.p = (Eigen::Matrix4d::Identity() - k) * state_.p;
  state_.used_accelerometer = true;
}

void KalmanAhrs::correct_yaw(const Vec3& mag, double gyro_z_variance, double dt_s) {
  // The field in earth axes should point north (+x, NWU) in the horizontal plane: its angle towards west is
  // the yaw error. A one-state Kalman filter weighs it against the gyro-propagated yaw.
  state_.yaw_variance_rad2 += gyro_z_variance;
  const Vec3 h = rotate(state_.q, normalised(mag));
  if (!(h.x() * h.x() + h.y() * h.y() > 0.0)) return;
  const double residual = std::atan2(h.y(), h.x());
  state_.magnetic_residual_deg = residual * units::kRadToDeg;
  state_.magnetometer_rejected = std::abs(state_.magnetic_residual_deg) > settings_.magnetic_rejection_deg;
  if (state_.magnetometer_rejected) {
    state_.rejected_for_s += dt_s;
    if (state_.rejected_for_s < settings_.recovery_trigger_period_s) return;
    // A "disturbance" this long is the filter's own yaw being wrong (start-up, or after a real disturbance
    // moved it): take the field again, as uncertain as at the start.
    state_.magnetometer_rejected = false;
    state_.yaw_variance_rad2 = squared(settings_.noise.initial_attitude_sd_deg * units::kDegToRad);
  }
  state_.rejected_for_s = 0.0;
  const double r = squared(settings_.noise.mag_heading_noise_deg * units::kDegToRad);
  const double gain = state_.yaw_variance_rad2 / (state_.yaw_variance_rad2 + r);
  state_.q = normalised(multiply(about_vertical(-gain * residual), state_.q));
  state_.yaw_variance_rad2 *= 1.0 - gain;
  state_.used_magnetometer = true;
}

void KalmanAhrs::update(const Vec3& gyro_radps, const Vec3& accel, const Vec3& mag, double dt_s) {
  state_.used_accelerometer = false;
  state_.used_magnetometer = false;
  state_.magnetometer_rejected = false;
  predict(gyro_radps, dt_s);
  // The adaptive step: in proportion to the angle turned this sample, so the descent keeps up with fast
  // turns; the floor keeps levelling a still capsule against gyro bias. A turn by a moves q by a/2.
  const double turned_rad = std::sqrt(norm_squared(gyro_radps)) * dt_s;
  const double step = 0.5 * (settings_.noise.gd_rate_gain * turned_rad + settings_.noise.gd_step_floor_deg * units::kDegToRad);
  if (norm_squared(accel) > 0.0) correct_tilt(accel, step);
  if (norm_squared(mag) > 0.0) correct_yaw(mag, squared(settings_.noise.gyro_noise_dps * units::kDegToRad * dt_s), dt_s);
}

}  // namespace wf::golden::method1
