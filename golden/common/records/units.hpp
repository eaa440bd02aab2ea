#pragma once
// Unit conversion factors, stated once for the whole project: inside, everything is SI (m, s, T, rad);
// files and settings carry mm, cm, uT and degrees (docs/files.md, docs/config.md).
#include <numbers>

namespace wf::golden::units {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;  ///< rad per degree
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;  ///< degrees per rad
inline constexpr double kMPerCm = 0.01;                         ///< m per cm
inline constexpr double kMPerMm = 0.001;                        ///< m per mm
inline constexpr double kMmPerM = 1000.0;                       ///< mm per m
inline constexpr double kUtPerT = 1e6;                          ///< uT per T
inline constexpr double kTPerUt = 1e-6;                         ///< T per uT
inline constexpr double kCmPerM = 100.0;                        ///< cm per m
inline constexpr double kSPerMs = 1e-3;                         ///< s per ms
inline constexpr double kMsPerS = 1000.0;                       ///< ms per s
inline constexpr double kPercent = 100.0;                       ///< percent per unit fraction
inline constexpr double kMilli = 1e-3;                          ///< the SI prefix milli (e.g. g per mg)
inline constexpr double kMicro = 1e-6;                          ///< the SI prefix micro (e.g. g per ug)

}  // namespace wf::golden::units
