#pragma once
// The one quantization primitive of the datapath: re-quantize an exact integer intermediate to a named
// format with that format's rounding and overflow, and report clipping (docs/model.md, "Arithmetic
// rules"). Products and sums are exact (int64 / int128) until cast, as in sc_fixed. The rounding and the
// saturation are fx::cast_raw's (model/fx/quantize.hpp, docs/fx.md), the implementation proven equal to
// SystemC's sc_fixed; this header only binds the model's formats and sticky status bits to it. Also the
// float <-> raw conversions used only at the chip boundary (registers, host fix, reports).
#include "model/formats/formats.hpp"
#include "model/fx/convert.hpp"
#include "model/fx/quantize.hpp"
#include "model/fx/wide.hpp"

#include <cassert>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <type_traits>

namespace wf::model {

/// Exact signed intermediate, wide enough for every product-sum of the datapath (RTL: <= 72 bits).
using fx::i128;
/// Exact unsigned intermediate.
using fx::u128;

/// Default bound on a cast's exact source, in bits: |v| < 2^(kExactBits - 1). Every intermediate of the
/// datapath has at most 73 (its cast table, model/datapath/cast_sites.def); 126 leaves fx::cast_raw the
/// headroom of its add-and-shift rounding in 128 bits.
inline constexpr int kExactBits = 126;

/// Integer type that holds a source of `Bits` bits exactly: int64 up to 64 bits, else int128.
template <int Bits>
using exact_t = std::conditional_t<(Bits <= 64), std::int64_t, i128>;

/// Casts exact value `v` (with `From` fraction bits, |v| < 2^(SrcBits-1)) to format `Fmt`: round per
/// Fmt's quantization, then saturate per its overflow mode (fx::cast_raw); a clip ORs `bit` into the
/// sticky `status`. V is int64 or int128; `from` overrides From when the source scale is data-dependent.
template <class Fmt, int From, int SrcBits = kExactBits, class V>
  requires(std::same_as<V, std::int64_t> || std::same_as<V, i128>)
constexpr std::int64_t cast(V v, std::uint32_t& status, std::uint32_t bit, int from = From) {
  static_assert(SrcBits >= 1 && SrcBits <= kExactBits, "cast: source bound out of range");
  constexpr int kVBits = static_cast<int>(sizeof(V) * 8);
  constexpr int kBound = SrcBits < kVBits ? SrcBits : kVBits;  // an int64 source is bounded by its type
  if constexpr (kBound < kVBits) {
    assert(v < (V{1} << (kBound - 1)) && v >= -(V{1} << (kBound - 1)));
  }
  const auto out = fx::cast_raw<V>(v, from, Fmt::info.fx(), kBound);
  status |= out.flags.overflowed ? bit : 0U;
  return static_cast<std::int64_t>(out.raw);
}

/// True when raw value `v` lies in format `f`'s range.
constexpr bool fits(i128 v, const FormatInfo& f) { return v >= f.min_raw() && v <= f.max_raw(); }

/// Boundary conversion real -> raw: the exact double, rounded to nearest (ties away from zero, fx RND_INF)
/// and saturated to `f` (fx::from_double_raw); NaN counts as beyond the maximum. Sets `clipped` on a clip.
inline std::int64_t to_raw(double x, const FormatInfo& f, bool& clipped) {
  if (std::isnan(x)) {
    clipped = true;
    return f.max_raw();
  }
  const fx::Format nearest{f.w, f.i, f.is_signed, fx::RND_INF, f.ovf == Ovf::SAT_SYM ? Ovf::SAT_SYM : Ovf::SAT};
  const auto out = fx::from_double_raw<std::int64_t>(x, nearest);
  clipped = clipped || out.flags.overflowed;
  return out.raw;
}

/// Boundary conversion raw -> real (reports only; never inside the datapath).
inline double to_real(std::int64_t raw, const FormatInfo& f) {
  return std::ldexp(static_cast<double>(raw), -f.f());
}

}  // namespace wf::model
