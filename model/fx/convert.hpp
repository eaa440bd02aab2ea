// Conversions between double and exact fixed-point mantissas, built on the shared cast_raw.
#pragma once

#include <bit>
#include <cstdint>

#include "model/fx/quantize.hpp"

namespace wf::fx {

namespace detail {

/// 2^e as a double, exact for -1074 <= e <= 1023 (constexpr, O(1) in the normal range).
constexpr double pow2(int e) noexcept {
  if (e >= -1022 && e <= 1023) return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52);
  double r = 1.0;
  const double step = e > 0 ? 2.0 : 0.5;
  for (int n = e > 0 ? e : -e; n > 0; --n) r *= step;
  return r;
}

/// Source fraction used to present +-infinity to cast_raw as a value beyond every format's range.
inline constexpr int inf_frac = -(1 << 20);

}  // namespace detail

/// Converts d into format dst: the double's exact binary value m * 2^e is quantized with dst.q and
/// then overflow-handled with dst.o (no intermediate rounding). NaN gives 0 with flags.invalid.
/// +-inf counts as an overflow beyond max/min: SAT gives max/min, SAT_SYM +-max, SAT_ZERO 0, and WRAP
/// saturates like SAT (a wrapped infinity has no value); flags.overflowed is set.
/// R is int64_t (dst.fits64()) or i128.
template <class R>
constexpr cast_out<R> from_double_raw(double d, const Format& dst) noexcept {
  const auto bits = std::bit_cast<std::uint64_t>(d);
  const bool neg = (bits >> 63) != 0;
  const int biased = static_cast<int>((bits >> 52) & 0x7FF);
  const std::uint64_t frac_bits = bits & ((std::uint64_t(1) << 52) - 1);
  if (biased == 0x7FF) {
    if (frac_bits != 0) return cast_out<R>{R(0), cast_flags{false, false, true}};
    Format sat = dst;
    if (sat.o == Ovf::WRAP) sat.o = Ovf::SAT;
    return cast_raw<R>(neg ? R(-1) : R(1), detail::inf_frac, sat, 2);
  }
  const std::uint64_t mant = biased == 0 ? frac_bits : (frac_bits | (std::uint64_t(1) << 52));
  const int exp2 = biased == 0 ? -1074 : biased - 1075;  // d = mant * 2^exp2
  const auto m = static_cast<std::int64_t>(mant);
  return cast_raw<R>(static_cast<R>(neg ? -m : m), -exp2, dst, 54);  // 53-bit magnitude + sign
}

/// The value raw * 2^-frac as a double, rounded to nearest (ties to even) when raw has more than
/// 53 significant bits; exact otherwise.
template <class R>
constexpr double to_double_raw(R raw, int frac) noexcept {
  return static_cast<double>(raw) * detail::pow2(-frac);
}

}  // namespace wf::fx
