// The one implementation of quantization and overflow handling (SystemC sc_fxnum cast semantics),
// used by both the template type fx::fixed and the runtime twin fx::dyn.
#pragma once

#include <cstdint>
#include <type_traits>

#include "model/fx/format.hpp"
#include "model/fx/wide.hpp"

namespace wf::fx {

/// What a cast did: set exactly when SystemC's sc_fxnum quantization_flag()/overflow_flag() would be.
struct cast_flags {
  bool overflowed = false;  ///< the (quantized) value was outside the target range; the overflow mode acted
  bool rounded = false;     ///< nonzero bits were dropped below the target LSB (the value changed)
  bool invalid = false;     ///< the source was NaN (conversion from double only); result is 0

  /// Accumulates flags (sticky status bits).
  constexpr cast_flags& operator|=(const cast_flags& b) noexcept {
    overflowed |= b.overflowed;
    rounded |= b.rounded;
    invalid |= b.invalid;
    return *this;
  }
  /// True if any flag is set.
  constexpr bool any() const noexcept { return overflowed || rounded || invalid; }
  /// Flag-wise equality.
  constexpr bool operator==(const cast_flags&) const = default;
};

namespace detail {

/// Unsigned twin of the signed raw type R (int64 -> uint64, i128 -> u128).
template <class R>
struct unsigned_of_s {
  using type = std::make_unsigned_t<R>;
};
template <>
struct unsigned_of_s<i128> {
  using type = u128;
};
template <class R>
using unsigned_of = typename unsigned_of_s<R>::type;

/// Bit count of the raw type R.
template <class R>
inline constexpr int bits_of = static_cast<int>(sizeof(R) * 8);

/// x * 2^k modulo 2^bits(R), without signed-shift pitfalls; k >= bits(R) gives 0.
template <class R>
[[gnu::always_inline]] constexpr R shl(R x, int k) noexcept {
  using U = unsigned_of<R>;
  return k >= bits_of<R> ? R(0) : static_cast<R>(static_cast<U>(x) << k);
}

/// v reduced to w bits: two's complement sign extension if is_signed, zero extension otherwise.
template <class R>
[[gnu::always_inline]] constexpr R wrap_bits(R v, int w, bool is_signed) noexcept {
  using U = unsigned_of<R>;
  if (w >= bits_of<R>) return v;
  const U mask = (U(1) << w) - 1;
  U m = static_cast<U>(v) & mask;
  if (is_signed && ((m >> (w - 1)) & 1U)) m |= ~mask;
  return static_cast<R>(m);
}

/// Largest mantissa of format f, in R (f must fit R).
template <class R>
[[gnu::always_inline]] constexpr R max_raw(const Format& f) noexcept {
  using U = unsigned_of<R>;
  const int mag = f.is_signed ? f.w - 1 : f.w;
  return static_cast<R>((U(1) << mag) - 1);
}

/// Smallest mantissa of format f, in R (f must fit R).
template <class R>
[[gnu::always_inline]] constexpr R min_raw(const Format& f) noexcept {
  return f.is_signed ? static_cast<R>(-max_raw<R>(f) - 1) : R(0);
}

/// Whether a quantization with dropped bits (sticky) rounds the floor result up by one LSB.
/// neg: source value negative; cmp: dropped part vs half an LSB (-1 below, 0 tie, +1 above);
/// odd: the floor result is odd.
[[gnu::always_inline]] constexpr bool round_up(Quant q, bool neg, int cmp, bool odd) noexcept {
  switch (q) {
    case Quant::TRN: return false;
    case Quant::TRN_ZERO: return neg;
    case Quant::RND: return cmp >= 0;
    case Quant::RND_ZERO: return cmp > 0 || (cmp == 0 && neg);
    case Quant::RND_MIN_INF: return cmp > 0;
    case Quant::RND_INF: return cmp > 0 || (cmp == 0 && !neg);
    case Quant::RND_CONV: return cmp > 0 || (cmp == 0 && odd);
  }
  return false;
}

}  // namespace detail

/// Raw result of a cast: the target mantissa (sign/zero extended in R) and what happened.
template <class R>
struct cast_out {
  R raw;             ///< target mantissa; value = raw * 2^-dst.frac()
  cast_flags flags;  ///< overflowed / rounded
};

/// Casts the exact value r * 2^-src_frac into format dst: quantization (dst.q) first, then overflow
/// handling (dst.o) on the quantized value, exactly as SystemC's scfx_rep::cast with n_bits = 0.
/// R is int64_t or i128; r must fit R, and dst must fit R (fits64() for int64_t, w <= 64 for i128).
/// src_bits bounds r (|r| < 2^(src_bits-1)); when it leaves headroom, rounding is one add and one shift.
template <class R>
[[gnu::always_inline]] constexpr cast_out<R> cast_raw(R r, int src_frac, const Format& dst,
                                                      int src_bits = detail::bits_of<R>) noexcept {
  using U = detail::unsigned_of<R>;
  constexpr int nb = detail::bits_of<R>;
  const R hi = detail::max_raw<R>(dst);
  const R lo = detail::min_raw<R>(dst);
  const bool sym = dst.o == Ovf::SAT_SYM && dst.is_signed;  // SAT_SYM: min itself overflows
  const int s = src_frac - dst.frac();                       // > 0: bits to drop; <= 0: left shift

  cast_out<R> out{R(0), {}};
  bool over = false;
  bool under = false;
  R val = R(0);  // the quantized value in target LSBs (meaningful only when it does not overflow)
  if (s > 0) {
    R q;
    if (s <= nb - 2 && src_bits <= nb - 2) {
      // Headroom: every mode is floor((r + bias) / 2^s) with a mode-dependent bias (no overflow).
      const R mask = static_cast<R>((U(1) << s) - 1);
      const R half = static_cast<R>(U(1) << (s - 1));
      const R neg = r < 0 ? R(1) : R(0);
      R bias = R(0);
      switch (dst.q) {
        case Quant::TRN: bias = R(0); break;
        case Quant::TRN_ZERO: bias = neg != 0 ? mask : R(0); break;
        case Quant::RND: bias = half; break;
        case Quant::RND_ZERO: bias = static_cast<R>(half - 1 + neg); break;
        case Quant::RND_MIN_INF: bias = static_cast<R>(half - 1); break;
        case Quant::RND_INF: bias = static_cast<R>(half - neg); break;
        case Quant::RND_CONV: bias = static_cast<R>(half - 1 + ((r >> s) & 1)); break;
      }
      q = static_cast<R>((r + bias) >> s);
      out.flags.rounded = (r & mask) != 0;
      if constexpr (!std::is_same_v<R, std::int64_t>) {
        // |q| <= 2^(src_bits-1-s) + 1: when that fits 64 bits, the overflow handling is the int64 cast of
        // q (no further shift), which the compiler cannot narrow by itself (it does not know src_bits).
        if (src_bits - s <= nb / 2 - 2 && dst.fits64()) {
          const auto n = cast_raw<std::int64_t>(static_cast<std::int64_t>(q), dst.frac(), dst, src_bits - s + 1);
          return cast_out<R>{static_cast<R>(n.raw), cast_flags{n.flags.overflowed, out.flags.rounded, false}};
        }
      }
    } else {
      int cmp;
      bool sticky;
      if (s < nb) {
        q = static_cast<R>(r >> s);  // floor
        const U rem = static_cast<U>(r) & ((U(1) << s) - 1);
        const U half = U(1) << (s - 1);
        sticky = rem != 0;
        cmp = rem < half ? -1 : (rem == half ? 0 : 1);
      } else {  // every bit of r lies below half an LSB, except r = min of R at s == nb (a tie)
        q = r < 0 ? R(-1) : R(0);
        sticky = r != 0;
        const R rmin = static_cast<R>(U(1) << (nb - 1));
        cmp = r >= 0 ? -1 : ((s == nb && r == rmin) ? 0 : 1);
      }
      if (sticky && detail::round_up(dst.q, r < 0, cmp, (q & 1) != 0)) q = static_cast<R>(q + 1);
      out.flags.rounded = sticky;
    }
    over = q > hi;
    under = sym ? q <= lo : q < lo;
    val = q;
  } else {
    const int k = -s;  // value in target LSBs is r * 2^k
    const R hi_k = k < nb ? static_cast<R>(hi >> k) : R(0);
    over = r > hi_k;
    if (dst.is_signed) {
      const bool lo_exact = k <= dst.w - 1;  // lo / 2^k is an integer
      const R lo_k = lo_exact ? static_cast<R>(lo >> k) : R(-1);
      under = sym ? r <= lo_k : (lo_exact ? r < lo_k : r < 0);
    } else {
      under = r < 0;
    }
    val = detail::shl(r, k);  // modulo 2^bits(R): exact unless overflowing, and right modulo 2^w for WRAP
  }
  out.flags.overflowed = over || under;
  switch (dst.o) {
    case Ovf::WRAP: out.raw = detail::wrap_bits(val, dst.w, dst.is_signed); break;
    // Overflow is the rare case in a datapath sized for its signals: one predicted branch is cheaper than
    // two conditional moves on the critical path.
    case Ovf::SAT: out.raw = __builtin_expect(over || under, 0) ? (over ? hi : lo) : val; break;
    case Ovf::SAT_ZERO: out.raw = (over || under) ? R(0) : val; break;
    case Ovf::SAT_SYM: out.raw = over ? hi : (under ? (dst.is_signed ? static_cast<R>(-hi) : R(0)) : val); break;
  }
  return out;
}

}  // namespace wf::fx
