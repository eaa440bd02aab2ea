#pragma once
// Number formats shared by the run-directory files (docs/files.md, "Common rules").
#include <cstdint>
#include "golden/common/records/units.hpp"


namespace wf::golden::io::detail {

inline constexpr int kBeltFieldDecimals = 4;  ///< belt.csv uT, as in thesis Fig 5.13 (13.8448)
inline constexpr int kTimeDecimals = 6;       ///< t_s: 1 us
inline constexpr int kLengthDecimals = 4;     ///< *_mm: 0.1 um
inline constexpr int kUnitDecimals = 7;       ///< unit vectors, quaternions, alpha: 1e-7
inline constexpr int kMomentDecimals = 6;     ///< A*m^2
inline constexpr int kMinImuDecimals = 5;     ///< capsule.csv floor, as the thesis's -0.22507 in Fig 3.13
/// Largest |t_s| a reader accepts, s (about 30 years): far beyond any exam (scenarios stop at 1e6 s), far
/// below what the writers can print (9e12 s at 1 us), so a time that reads cannot fail to be written.
inline constexpr double kMaxTimeS = 1e9;
/// Largest |length| a reader accepts, mm (1000 km): a position beyond it is damage, not a capsule.
inline constexpr double kMaxLengthMm = 1e9;
/// Largest |field| a belt.csv reader accepts, uT (0.1 T, above any magnetometer's full scale).
inline constexpr double kMaxBeltFieldUt = 1e5;
/// Largest |component| of a unit vector, quaternion or alpha a reader accepts (rounding allowed).
inline constexpr double kMaxUnitComponent = 1.5;
/// Largest |moment component| a truth.csv reader accepts, A*m^2.
inline constexpr double kMaxMomentAm2 = 1e3;
inline constexpr std::int64_t kInt8Min = -128;
inline constexpr std::int64_t kInt8Max = 127;
inline constexpr std::int64_t kUint8Max = 255;
inline constexpr std::int64_t kInt16Min = -32768;
inline constexpr std::int64_t kInt16Max = 32767;

}  // namespace wf::golden::io::detail
