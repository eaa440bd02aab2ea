#pragma once
// The hardware AHRS (docs/method1.md): a quaternion complementary filter with cross-product feedback of the
// gravity and magnetic-west residuals (the revised Madgwick filter of x-io Fusion), a start-up gain
// ramp-down, and acceleration / magnetic rejection with recovery. Earth frame: x magnetic north
// (horizontal), y west, z up (NWU). The fixed-point model mirrors update() operation by operation.
#include "golden/algorithms/method1/vector_ops.hpp"

namespace wf::golden::method1 {

/// Settings of the hardware AHRS, in user units; set_settings() derives the working constants. The defaults
/// are x-io Fusion's (what the comparison with it runs); a run's settings come from [ahrs] (AhrsConfig,
/// hardware_ahrs_settings), whose gain is lower for a calibrated gyroscope (docs/method1.md).
struct HardwareAhrsSettings {
  double gain = 0.5;                      ///< feedback gain after start-up (rad/s per unit residual)
  double initial_gain = 10.0;             ///< feedback gain at start-up, ramped linearly down to gain
  double initialisation_period_s = 3.0;   ///< start-up ramp duration, s
  double gyroscope_range_dps = 250.0;     ///< gyro full scale, deg/s; > 98 % of it restarts (0 = off)
  double acceleration_rejection_deg = 10.0;  ///< gravity residual above which accel is ignored (0 = off)
  double magnetic_rejection_deg = 10.0;      ///< west residual above which mag is ignored (0 = off)
  double recovery_trigger_period_s = 5.0;    ///< rejection this long forces the sensor back, s (0 = off)
  double sample_period_s = 0.02;          ///< nominal sample period, s (turns the recovery period into samples)
};

/// Constants derived once from the settings (none are computed in update()).
struct HardwareAhrsConstants {
  double gain = 0.0;                   ///< steady-state gain
  double initial_gain = 0.0;           ///< start-up gain
  double ramp_rate_per_s = 0.0;        ///< gain decrease per second during start-up
  double gyroscope_limit_radps = 0.0;  ///< |omega| per axis above which the filter restarts, rad/s
  double acceleration_rejection = 0.0; ///< limit on |half accel feedback|^2 = (sin(angle)/2)^2
  double magnetic_rejection = 0.0;     ///< limit on |half mag feedback|^2
  int recovery_trigger_period = 0;     ///< samples
};

/// Internal state and flags, all readable for inspection and for the fixed-point comparison.
struct HardwareAhrsState {
  Quaternion q;                        ///< attitude: sensor axes -> earth axes
  double ramped_gain = 0.0;            ///< gain used in this sample
  bool initialising = true;            ///< start-up ramp in progress
  bool angular_rate_recovery = false;  ///< restarted because the gyro exceeded its range
  bool accelerometer_ignored = false;  ///< accel feedback not applied in the last sample
  bool magnetometer_ignored = false;   ///< mag feedback not applied in the last sample
  bool accelerometer_recovery = false; ///< accel above its rejection limit but forced back in the last sample
  bool magnetometer_recovery = false;  ///< mag above its rejection limit but forced back in the last sample
  int acceleration_recovery_trigger = 0;  ///< rejection counter, 0 .. recovery_trigger_period
  int acceleration_recovery_timeout = 0;  ///< threshold the trigger must pass to force accel back
  int magnetic_recovery_trigger = 0;      ///< as above for the magnetometer
  int magnetic_recovery_timeout = 0;
  Vec3 half_accelerometer_feedback = Vec3::Zero();   ///< (accel_hat x g_est)/2 style residual, unitless
  Vec3 half_magnetometer_feedback = Vec3::Zero();    ///< (west_meas_hat x west_est)/2 style residual
};

/// The hardware attitude filter.
class HardwareAhrs {
 public:
  /// A filter with default settings, reset to the identity attitude.
  HardwareAhrs();
  /// A filter with the given settings, reset.
  explicit HardwareAhrs(const HardwareAhrsSettings& settings);

  /// Stores the settings and derives the constants; keeps the attitude (as after reset when new).
  void set_settings(const HardwareAhrsSettings& settings);
  /// Back to the identity attitude and the start-up ramp.
  void reset();

  /// One sample: gyro in rad/s (sensor axes), accel and mag in any units (only directions matter;
  /// the zero vector means "no reading"), dt in s.
  void update(const Vec3& gyro_radps, const Vec3& accel, const Vec3& mag, double dt_s);

  /// Attitude: sensor axes -> earth (NWU) axes.
  const Quaternion& quaternion() const { return state_.q; }
  /// Everything inside the filter.
  const HardwareAhrsState& state() const { return state_; }
  /// The derived constants.
  const HardwareAhrsConstants& constants() const { return constants_; }
  /// The settings as given.
  const HardwareAhrsSettings& settings() const { return settings_; }
  /// Sets the attitude (e.g. to start from a known pose in tests).
  void set_quaternion(const Quaternion& q) { state_.q = q; }

  /// Estimated gravity direction ("up") in sensor axes, halved: third row of R(q), times 1/2.
  Vec3 half_gravity() const;
  /// Estimated magnetic west in sensor axes, halved: second row of R(q), times 1/2.
  Vec3 half_west() const;

 private:
  HardwareAhrsSettings settings_;
  HardwareAhrsConstants constants_;
  HardwareAhrsState state_;
};

/// sensor x reference, or its unit vector when the two are more than 90 deg apart (so the feedback
/// keeps full strength instead of fading towards 180 deg).
Vec3 ahrs_feedback(const Vec3& sensor, const Vec3& reference);

}  // namespace wf::golden::method1
