// Hardware AHRS (docs/method1.md). The update is a fixed sequence of multiplies, adds, one normalisation
// per residual and one for the quaternion; the fixed-point model repeats it step for step.
#include "golden/algorithms/method1/hardware_ahrs.hpp"
#include "golden/common/records/units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace wf::golden::method1 {
namespace {

using units::kDegToRad;
/// Fraction of the gyro full scale above which readings are treated as clipped.
constexpr double kGyroRangeMargin = 0.98;
/// The rejection counter falls this many steps per accepted sample (rises 1 per rejected one), so
/// occasional rejections never add up to a forced recovery.
constexpr int kTriggerDecay = 9;

/// Limit on |half residual|^2 for a rejection angle (residual magnitude is sin(angle)/2).
double rejection_limit(double angle_deg) {
  if (angle_deg <= 0.0) return std::numeric_limits<double>::infinity();
  const double half_sin = 0.5 * std::sin(angle_deg * kDegToRad);
  return half_sin * half_sin;
}

/// One sensor's accept / reject / forced-recovery decision (shared by accel and mag).
/// Returns true when the residual is to be used; `recovered` says it was used only because the recovery
/// trigger forced it back (the chip's live AccRecovery / MagRecovery flag).
bool accept_residual(double residual_sq, double limit, bool initialising, int period, int& trigger,
                     int& timeout, bool& recovered) {
  bool ignored = true;
  if (initialising || residual_sq <= limit) {
    ignored = false;
    trigger -= kTriggerDecay;
  } else {
    trigger += 1;
  }
  recovered = false;
  if (trigger > timeout) {
    timeout = 0;  // keep accepting until the trigger has decayed back to zero
    recovered = ignored;
    ignored = false;
  } else {
    timeout = period;
  }
  trigger = std::clamp(trigger, 0, period);
  return !ignored;
}

}  // namespace

Vec3 ahrs_feedback(const Vec3& sensor, const Vec3& reference) {
  const Vec3 c = cross(sensor, reference);
  if (dot(sensor, reference) < 0.0) return normalised(c);
  return c;
}

HardwareAhrs::HardwareAhrs() : HardwareAhrs(HardwareAhrsSettings{}) {}

HardwareAhrs::HardwareAhrs(const HardwareAhrsSettings& settings) {
  set_settings(settings);
  reset();
}

void HardwareAhrs::set_settings(const HardwareAhrsSettings& settings) {
  settings_ = settings;
  HardwareAhrsConstants k;
  k.gain = settings.gain;
  k.initial_gain = std::max(settings.initial_gain, settings.gain);
  k.ramp_rate_per_s = settings.initialisation_period_s > 0.0
                          ? (k.initial_gain - k.gain) / settings.initialisation_period_s
                          : std::numeric_limits<double>::infinity();
  k.gyroscope_limit_radps = settings.gyroscope_range_dps > 0.0
                                ? kGyroRangeMargin * settings.gyroscope_range_dps * kDegToRad
                                : std::numeric_limits<double>::infinity();
  k.acceleration_rejection = rejection_limit(settings.acceleration_rejection_deg);
  k.magnetic_rejection = rejection_limit(settings.magnetic_rejection_deg);
  k.recovery_trigger_period =
      settings.sample_period_s > 0.0
          ? static_cast<int>(std::lround(settings.recovery_trigger_period_s / settings.sample_period_s))
          : 0;
  if (k.gain == 0.0 || k.recovery_trigger_period == 0) {  // rejection needs a recovery path
    k.acceleration_rejection = std::numeric_limits<double>::infinity();
    k.magnetic_rejection = std::numeric_limits<double>::infinity();
  }
  constants_ = k;
  if (!state_.initialising) state_.ramped_gain = k.gain;
}

void HardwareAhrs::reset() {
  state_ = HardwareAhrsState{};
  state_.ramped_gain = constants_.initial_gain;
  state_.initialising = true;
  state_.acceleration_recovery_timeout = constants_.recovery_trigger_period;
  state_.magnetic_recovery_timeout = constants_.recovery_trigger_period;
}

Vec3 HardwareAhrs::half_gravity() const {
  const Quaternion& q = state_.q;
  return {q.x * q.z - q.w * q.y, q.y * q.z + q.w * q.x, q.w * q.w - 0.5 + q.z * q.z};
}

Vec3 HardwareAhrs::half_west() const {
  const Quaternion& q = state_.q;
  return {q.x * q.y + q.w * q.z, q.w * q.w - 0.5 + q.y * q.y, q.y * q.z - q.w * q.x};
}

void HardwareAhrs::update(const Vec3& gyro_radps, const Vec3& accel, const Vec3& mag, double dt_s) {
  const HardwareAhrsConstants& k = constants_;
  HardwareAhrsState& s = state_;

  // 1. A clipped gyro makes the attitude unreliable: restart the ramp, keeping the attitude.
  if (std::abs(gyro_radps.x()) > k.gyroscope_limit_radps || std::abs(gyro_radps.y()) > k.gyroscope_limit_radps ||
      std::abs(gyro_radps.z()) > k.gyroscope_limit_radps) {
    const Quaternion keep = s.q;
    reset();
    s.q = keep;
    s.angular_rate_recovery = true;
  }

  // 2. Start-up: high gain for fast convergence from the identity, ramped down linearly.
  if (s.initialising) {
    s.ramped_gain -= k.ramp_rate_per_s * dt_s;
    if (s.ramped_gain < k.gain || k.gain == 0.0) {
      s.ramped_gain = k.gain;
      s.initialising = false;
      s.angular_rate_recovery = false;
    }
  }

  const Vec3 half_g = half_gravity();

  // 3. Gravity residual: measured up (accel direction) x estimated up.
  Vec3 accel_term = Vec3::Zero();
  s.accelerometer_ignored = true;
  s.accelerometer_recovery = false;
  if (norm_squared(accel) > 0.0) {
    s.half_accelerometer_feedback = ahrs_feedback(normalised(accel), half_g);
    if (accept_residual(norm_squared(s.half_accelerometer_feedback), k.acceleration_rejection, s.initialising,
                        k.recovery_trigger_period, s.acceleration_recovery_trigger,
                        s.acceleration_recovery_timeout, s.accelerometer_recovery)) {
      s.accelerometer_ignored = false;
      accel_term = s.half_accelerometer_feedback;
    }
  }

  // 4. Magnetic residual: measured west (up x mag) x estimated west. Only the horizontal part of the
  //    field matters, so inclination and any vertical disturbance do not tilt the attitude.
  Vec3 mag_term = Vec3::Zero();
  s.magnetometer_ignored = true;
  s.magnetometer_recovery = false;
  const Vec3 west_measured = cross(half_g, mag);
  if (norm_squared(west_measured) > 0.0) {
    s.half_magnetometer_feedback = ahrs_feedback(normalised(west_measured), half_west());
    if (accept_residual(norm_squared(s.half_magnetometer_feedback), k.magnetic_rejection, s.initialising,
                        k.recovery_trigger_period, s.magnetic_recovery_trigger, s.magnetic_recovery_timeout,
                        s.magnetometer_recovery)) {
      s.magnetometer_ignored = false;
      mag_term = s.half_magnetometer_feedback;
    }
  }

  // 5. Corrected half rate, then first-order integration q += q * (0, w/2) dt, and normalisation.
  const Vec3 half_rate = 0.5 * gyro_radps + s.ramped_gain * (accel_term + mag_term);
  const Quaternion dq = multiply_vector(s.q, half_rate * dt_s);
  s.q = normalised(Quaternion{s.q.w + dq.w, s.q.x + dq.x, s.q.y + dq.y, s.q.z + dq.z});
}

}  // namespace wf::golden::method1
