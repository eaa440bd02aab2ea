#pragma once
// Calibration (eq 3.3): accelerometer and gyroscope raw - offset, magnetometer S * raw + b.
// Outputs stay in sensor LSB (the AHRS normalizes accel and mag; the gyro scale is a register there).
#include "model/datapath/registers.hpp"

#include <array>
#include <cstdint>

namespace wf::model {

/// Raw register values used by the calibration block.
struct CalibSettings {
  std::array<std::int64_t, 3> acc_off{};   ///< ImuOffset, LSB
  std::array<std::int64_t, 3> gyro_off{};  ///< ImuOffset, LSB
  std::array<std::int64_t, 9> mag_s{};     ///< MagScale, row-major S
  std::array<std::int64_t, 3> mag_b{};     ///< MagOffset, LSB
  std::int64_t mag_clip = 0;               ///< Count16: a sample with any |raw| >= this is clipped, LSB
  /// Reads the settings from the register file.
  static CalibSettings from(const RegisterFile& r);
};

/// Calibrated IMU sample.
struct CalibOut {
  std::array<std::int64_t, 3> acc{};   ///< ImuCal, LSB
  std::array<std::int64_t, 3> gyro{};  ///< ImuCal, LSB
  std::array<std::int64_t, 3> mag{};   ///< MagCal, LSB
};

/// The calibration block (combinational).
class CalibBlock {
 public:
  /// Calibrates one IMU sample (ImuRaw inputs). A clipped magnetometer sample (any |raw| >= MagClip)
  /// gives the zero vector, which the AHRS reads as "no reading". Calibration clips set sticky SatCalib.
  static CalibOut step(const std::array<std::int64_t, 3>& acc, const std::array<std::int64_t, 3>& gyro,
                       const std::array<std::int64_t, 3>& mag, const CalibSettings& s, std::uint32_t& status);
};

}  // namespace wf::model
