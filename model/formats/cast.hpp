#pragma once
// The one quantization primitive of the datapath: re-quantize an exact integer intermediate to a named
// format with that format's rounding and overflow, and report clipping (docs/model.md). Products and sums
// are exact (int64 / int128) until cast, as in sc_fixed. Also the float<->raw conversions used only at
// the chip boundary (registers, host fix, reports).
#include "model/formats/formats.hpp"

#include <cmath>
#include <cstdint>

namespace wf::model {

/// Exact signed intermediate, wide enough for every product-sum of the datapath (RTL: <= 72 bits).
__extension__ typedef __int128 i128;
/// Exact unsigned intermediate (sums of squares).
__extension__ typedef unsigned __int128 u128;

/// Shifts `v` right by `s` > 0 bits with quantization `q` (TRN floors, RND half up, RND_CONV half even).
constexpr i128 shift_round(i128 v, int s, Quant q) {
  if (s <= 0) return v * (i128{1} << -s);
  const i128 floor = v >> s;  // arithmetic shift: floor division by 2^s
  if (q == Quant::TRN) return floor;
  const i128 rem = v - floor * (i128{1} << s);  // 0 <= rem < 2^s
  const i128 half = i128{1} << (s - 1);
  if (rem > half) return floor + 1;
  if (rem < half) return floor;
  if (q == Quant::RND) return floor + 1;
  return (floor & 1) != 0 ? floor + 1 : floor;  // RND_CONV: ties to even
}

/// Clips `v` to format `f`'s range; sets `clipped` when it had to.
constexpr std::int64_t saturate(i128 v, const FormatInfo& f, bool& clipped) {
  const i128 hi = f.max_raw();
  const i128 lo = f.min_raw();
  if (v > hi) {
    clipped = true;
    return f.max_raw();
  }
  if (v < lo) {
    clipped = true;
    return f.min_raw();
  }
  return static_cast<std::int64_t>(v);
}

/// Casts exact value `v` (with `From` fraction bits) to format `Fmt`: round per Fmt's quantization, then
/// saturate; a clip ORs `bit` into the sticky `status`.
template <class Fmt, int From>
constexpr std::int64_t cast(i128 v, std::uint32_t& status, std::uint32_t bit) {
  bool clipped = false;
  const std::int64_t r = saturate(shift_round(v, From - Fmt::F, Fmt::info.quant), Fmt::info, clipped);
  if (clipped) status |= bit;
  return r;
}

/// True when raw value `v` lies in format `f`'s range.
constexpr bool fits(i128 v, const FormatInfo& f) { return v >= f.min_raw() && v <= f.max_raw(); }

/// Boundary conversion real -> raw: round to nearest (half away from zero) and saturate to `f`.
inline std::int64_t to_raw(double x, const FormatInfo& f, bool& clipped) {
  const double scaled = std::ldexp(x, f.f());
  if (!(scaled < 9.2e18)) {  // also catches NaN
    clipped = true;
    return f.max_raw();
  }
  if (scaled < -9.2e18) {
    clipped = true;
    return f.min_raw();
  }
  return saturate(static_cast<i128>(std::llround(scaled)), f, clipped);
}

/// Boundary conversion raw -> real (reports only; never inside the datapath).
inline double to_real(std::int64_t raw, const FormatInfo& f) {
  return std::ldexp(static_cast<double>(raw), -f.f());
}

}  // namespace wf::model
