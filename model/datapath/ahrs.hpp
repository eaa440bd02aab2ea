#pragma once
// AHRS (the hardware algorithm, docs/method1.md): quaternion complementary filter with cross-product feedback of
// the gravity and magnetic-west residuals (revised Madgwick filter of x-io Fusion, NWU earth frame),
// start-up gain ramp-down, acceleration / magnetic rejection with recovery, restart on gyro over-range.
// Gains are pre-multiplied by the sample period (registers Gain*, GyroScaleX/Y/Z), so the update loop holds
// no division and no constant that a register could carry.
#include "model/datapath/registers.hpp"

#include <array>
#include <cstdint>

namespace wf::model {

/// Raw register values used by the AHRS.
struct AhrsSettings {
  std::array<std::int64_t, 3> gyro_scale{};  ///< GyroScale per IMU axis: 0.5 * rad/s per LSB * dt * calibrated scale
  std::int64_t gyro_range = 0;  ///< ImuCal: restart above this |calibrated gyro|, LSB
  std::int64_t gain = 0;        ///< GainDt: gain * dt after start-up
  std::int64_t gain_init = 0;   ///< GainDt: gain * dt at start-up
  std::int64_t gain_step = 0;   ///< GainDt: ramp decrement per sample
  std::int64_t acc_reject = 0;  ///< Threshold on |half feedback|^2
  std::int64_t mag_reject = 0;  ///< Threshold on |half feedback|^2
  std::int64_t recovery_period = 0;  ///< Count16, samples
  /// Reads the settings from the register file.
  static AhrsSettings from(const RegisterFile& r);
};

/// The AHRS block. State: quaternion, ramped gain, recovery counters.
class AhrsBlock {
 public:
  /// Identity attitude and start-up state (x-io FusionAhrsReset).
  void reset(const AhrsSettings& s);
  /// One sample with calibrated gyro and accel (ImuCal) and magnetometer (MagCal). Clips set SatAhrs,
  /// zero vectors met in a feedback normalization set ZeroNorm, an over-range gyro sets GyroRestart.
  void step(const std::array<std::int64_t, 3>& gyro, const std::array<std::int64_t, 3>& acc,
            const std::array<std::int64_t, 3>& mag, const AhrsSettings& s, std::uint32_t& status);
  /// Quat raw (w, x, y, z).
  const std::array<std::int64_t, 4>& quat() const { return q_; }
  /// Live flags of the last step (Initialising ... RateRecovery of status.def).
  std::uint32_t flags() const { return flags_; }
  /// Current ramped gain * dt, GainDt raw (for tests).
  std::int64_t ramped_gain() const { return gain_; }

 private:
  void restart(const AhrsSettings& s);
  std::array<std::int64_t, 4> q_{};  ///< Quat raw
  std::int64_t gain_ = 0;            ///< GainDt raw
  bool initialising_ = true;
  bool rate_recovery_ = false;
  std::int64_t acc_trigger_ = 0, acc_timeout_ = 0, mag_trigger_ = 0, mag_timeout_ = 0;  ///< samples
  std::uint32_t flags_ = 0;
};

}  // namespace wf::model
