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

}  // namespace wf::golden::units
