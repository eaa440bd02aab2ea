#pragma once
// The thesis's AHRS (its reference [101], Wang, Zhang and Sun 2015; the sensor-fusion scheme of Fig 3.3a): a
// quaternion Kalman filter whose process model is the gyro's quaternion kinematics and whose measurement is a
// quaternion computed from the accelerometer by adaptive-step gradient descent, the step in proportion to the
// turn rate; the magnetometer is kept out of that descent and corrects yaw alone, so a disturbed field cannot
// tilt the attitude. docs/method1.md, "Kalman AHRS". Same earth frame as the other filters (NWU).
#include "golden/algorithms/method1/vector_ops.hpp"
#include "golden/common/config/config.hpp"

#include <Eigen/Core>

namespace wf::golden::method1 {

/// Settings of the Kalman AHRS: the [ahrs] kalman_* keys, plus the magnetic rejection angle the filters share.
struct KalmanAhrsSettings {
  KalmanAhrsConfig noise;                ///< noise figures and descent settings (golden/common/config/config.hpp)
  double magnetic_rejection_deg = 10.0;  ///< a magnetic yaw residual beyond this is a disturbance: ignored, deg
  double recovery_trigger_period_s = 5.0;  ///< a rejection lasting this long is taken as a wrong yaw: accepted, s
};

/// Internal state, readable for inspection and tests.
struct KalmanAhrsState {
  Quaternion q;                                            ///< attitude: sensor axes -> earth axes
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();  ///< quaternion error covariance (the filter sets it from its settings)
  double yaw_variance_rad2 = 0.0;               ///< yaw error variance of the magnetic correction, rad^2 (likewise)
  Quaternion measured;                                     ///< last accelerometer quaternion (descent result)
  double magnetic_residual_deg = 0.0;                      ///< last magnetic yaw residual, deg
  bool used_accelerometer = false;                         ///< the last step had an accelerometer measurement
  bool used_magnetometer = false;                          ///< the last step corrected yaw from the field
  bool magnetometer_rejected = false;                      ///< the last residual was beyond the rejection angle
  double rejected_for_s = 0.0;                             ///< how long the field has been rejected without a break, s
};

/// The Kalman AHRS.
class KalmanAhrs {
 public:
  /// A filter with the given settings at the identity attitude.
  explicit KalmanAhrs(const KalmanAhrsSettings& settings = {});

  /// Starts from the attitude that explains one accel and mag reading (TRIAD); with no usable field,
  /// levelled from gravity alone (yaw arbitrary); a zero accel leaves the identity.
  void initialise(const Vec3& accel, const Vec3& mag);

  /// One sample: gyro rad/s, accel and mag any units (zero = no reading), dt s.
  void update(const Vec3& gyro_radps, const Vec3& accel, const Vec3& mag, double dt_s);

  /// Attitude: sensor axes -> earth (NWU) axes.
  const Quaternion& quaternion() const { return state_.q; }
  /// Everything inside the filter.
  const KalmanAhrsState& state() const { return state_; }

 private:
  void predict(const Vec3& gyro_radps, double dt_s);
  void correct_tilt(const Vec3& accel, double step);
  void correct_yaw(const Vec3& mag, double gyro_z_variance, double dt_s);

  KalmanAhrsSettings settings_;
  KalmanAhrsState state_;
};

/// The accelerometer's quaternion (the filter's measurement): gradient descent on the gravity objective
/// |R(q)^T (0,0,1) - a|^2 from `start`, `iterations` normalised steps of size `step` (halved whenever a step
/// does not lower the objective). Rotations about the earth's vertical leave the objective unchanged, so the
/// result keeps the start's yaw to first order.
Quaternion accelerometer_quaternion(const Quaternion& start, const Vec3& accel_unit, double step, int iterations);

}  // namespace wf::golden::method1
