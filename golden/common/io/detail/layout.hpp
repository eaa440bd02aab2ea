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
inline constexpr std::int64_t kInt8Min = -128;
inline constexpr std::int64_t kInt8Max = 127;
inline constexpr std::int64_t kUint8Max = 255;
inline constexpr std::int64_t kInt16Min = -32768;
inline constexpr std::int64_t kInt16Max = 32767;

}  // namespace wf::golden::io::detail
