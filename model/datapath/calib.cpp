// Calibration; operation sequence: docs/model.md, "calib".
#include "model/datapath/calib.hpp"
#include "model/formats/rules.hpp"

#include "model/datapath/cast_sites.hpp"

namespace wf::model {

CalibSettings CalibSettings::from(const RegisterFile& r) {
  CalibSettings s;
  for (int i = 0; i < 3; ++i) {
    s.acc_off[i] = r.get(static_cast<Reg>(static_cast<int>(Reg::AccOffX) + i));
    s.gyro_off[i] = r.get(static_cast<Reg>(static_cast<int>(Reg::GyroOffX) + i));
    s.mag_b[i] = r.get(static_cast<Reg>(static_cast<int>(Reg::MagOffX) + i));
  }
  for (int k = 0; k < 9; ++k) s.mag_s[k] = r.get(static_cast<Reg>(static_cast<int>(Reg::MagS00) + k));
  s.mag_clip = r.get(Reg::MagClip);
  return s;
}

CalibOut CalibBlock::step(const std::array<std::int64_t, 3>& acc, const std::array<std::int64_t, 3>& gyro,
                          const std::array<std::int64_t, 3>& mag, const CalibSettings& s, std::uint32_t& status_out) {
  // Clips collect in a local word (a register) and reach the caller's sticky status once, at the end.
  std::uint32_t status = 0;
  constexpr int kOffF = fmts::ImuOffset::F;
  // ImuCal has the offset LSB and ImuRaw is integer (model/formats/rules.hpp).
  CalibOut out;
  for (int i = 0; i < 3; ++i) {
    // raw - offset is exact in ImuCal (one more integer bit than either operand): never clips.
    out.acc[i] = site::CalibImu::apply(acc[i] * (std::int64_t{1} << kOffF) - s.acc_off[i], status, sticky::SatCalib);
    out.gyro[i] = site::CalibImu::apply(gyro[i] * (std::int64_t{1} << kOffF) - s.gyro_off[i], status, sticky::SatCalib);
  }
  // A saturated axis (the capsule's own magnet does this) leaves no usable direction.
  bool clipped = false;
  for (const std::int64_t m : mag) clipped = clipped || m >= s.mag_clip || -m >= s.mag_clip;
  if (clipped) {
    status_out |= status;
    return out;  // out.mag stays the zero vector
  }
  constexpr int kSF = fmts::MagScale::F;
  constexpr int kBShift = kSF - fmts::MagOffset::F;
  // kBShift >= 0: a rule of model/formats/rules.hpp.
  for (int i = 0; i < 3; ++i) {
    std::int64_t sum = s.mag_b[i] * (std::int64_t{1} << kBShift);  // 42 bits at most (site::CalibMag)
    for (int j = 0; j < 3; ++j) sum += s.mag_s[3 * i + j] * mag[j];
    out.mag[i] = site::CalibMag::apply(sum, status, sticky::SatCalib);  // eq 3.3
  }
  status_out |= status;
  return out;
}

}  // namespace wf::model
