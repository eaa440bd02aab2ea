// wf::fx::fixed<W, I, S, Q, O>: a fixed-point value type with SystemC sc_fixed / sc_ufixed semantics.
#pragma once

#include <compare>
#include <concepts>
#include <cstdint>
#include <type_traits>

#include "model/fx/convert.hpp"
#include "model/fx/format.hpp"
#include "model/fx/modes.hpp"
#include "model/fx/quantize.hpp"
#include "model/fx/wide.hpp"

namespace wf::fx {

namespace detail {
/// Storage of a W-bit mantissa: int64 when it fits, uint64 for 64-bit unsigned, i128 for exact wide values.
template <int W, bool S>
using storage_t = std::conditional_t<(S ? W <= 64 : W <= 63), std::int64_t,
                                     std::conditional_t<(!S && W == 64), std::uint64_t, i128>>;
/// Signed working integer: int64 when every format involved fits 64 bits, else i128.
template <bool Fits64>
using int_for_t = std::conditional_t<Fits64, std::int64_t, i128>;
}  // namespace detail

/// A fixed-point number: W bits (1..64 for user formats; exact intermediates up to 128), I integer bits
/// (sign included; may be negative or exceed W), two's complement if S, quantization Q and overflow O
/// applied whenever a value is assigned or cast into this type. value = raw() * 2^-(W - I).
/// +, -, * return exact results in a grown format (see format.hpp); they never round or overflow.
template <int W, int I, bool S = true, Quant Q = TRN, Ovf O = WRAP>
class fixed {
  static_assert(W >= 1, "fx::fixed needs at least one bit");
  static_assert(S ? W <= max_exact_width : W < max_exact_width,
                "fx::fixed exceeds 128 bits (signed) / 127 bits (unsigned): cast operands to narrower formats first");

 public:
  /// Mantissa storage type.
  using raw_type = detail::storage_t<W, S>;
  /// This type's format as a runtime value (shared with fx::dyn).
  static constexpr Format format{W, I, S, Q, O};
  static constexpr int width = W;             ///< total bits
  static constexpr int int_bits = I;          ///< integer bits (sign included)
  static constexpr int frac_bits = W - I;     ///< fraction bits; LSB = 2^-frac_bits
  static constexpr bool is_signed = S;        ///< two's complement if true
  static constexpr Quant quant_mode = Q;      ///< quantization mode of casts into this type
  static constexpr Ovf ovf_mode = O;          ///< overflow mode of casts into this type

  /// Zero.
  constexpr fixed() noexcept = default;

  /// Assigns/casts any fixed value into this format: quantization Q, then overflow O (sc_fixed assignment).
  template <int W2, int I2, bool S2, Quant Q2, Ovf O2>
  constexpr fixed(const fixed<W2, I2, S2, Q2, O2>& x) noexcept  // NOLINT(google-explicit-constructor)
      : raw_(cast_from(x).raw) {}

  /// Converts a double (exact value, quantization Q, overflow O); NaN -> 0, +-inf -> saturated (see convert.hpp).
  constexpr explicit fixed(double d) noexcept : raw_(static_cast<raw_type>(from_double_raw<cast_int>(d, format).raw)) {}

  /// Converts an integer exactly, then applies overflow O.
  template <std::integral T>
  constexpr explicit fixed(T v) noexcept : raw_(from_integer(v).raw) {}

  /// Builds a value from raw two's-complement (or unsigned) bits: the low W bits of bits are taken.
  static constexpr fixed from_raw(std::int64_t bits) noexcept
    requires(W <= 64)
  {
    return make(static_cast<raw_type>(detail::wrap_bits(static_cast<i128>(bits), W, S)));
  }
  /// Builds a value from a mantissa already in range (no check); for exact results and tests.
  static constexpr fixed from_raw_exact(raw_type raw) noexcept { return make(raw); }

  /// Converts a double and reports whether it rounded, overflowed or was NaN.
  static constexpr auto from_double_report(double d) noexcept;

  /// The mantissa (sign- or zero-extended): value = raw() * 2^-frac_bits.
  /// The range is a class invariant; stating it lets the compiler drop impossible overflow checks.
  constexpr raw_type raw() const noexcept {
    if (raw_ < raw_min || raw_ > raw_max) __builtin_unreachable();
    return raw_;
  }
  /// The low W bits of the mantissa as an unsigned pattern (the bits a register would hold).
  constexpr std::uint64_t bits() const noexcept
    requires(W <= 64)
  {
    const auto u = static_cast<std::uint64_t>(raw_);
    return W == 64 ? u : (u & ((std::uint64_t(1) << W) - 1));
  }
  /// The value as a double (nearest, ties to even, if more than 53 significant bits).
  constexpr double to_double() const noexcept { return to_double_raw(raw_, frac_bits); }
  /// Explicit conversion to double (boundary use only).
  constexpr explicit operator double() const noexcept { return to_double(); }

  /// Mantissa range of the format.
  static constexpr raw_type raw_min = static_cast<raw_type>(detail::min_raw<i128>(format));
  static constexpr raw_type raw_max = static_cast<raw_type>(detail::max_raw<i128>(format));

  /// Largest representable value.
  static constexpr fixed max() noexcept { return make(static_cast<raw_type>(detail::max_raw<i128>(format))); }
  /// Smallest representable value (most negative, or 0 if unsigned).
  static constexpr fixed min() noexcept { return make(static_cast<raw_type>(detail::min_raw<i128>(format))); }
  /// One LSB (2^-frac_bits).
  static constexpr fixed lsb() noexcept { return make(raw_type(1)); }

  /// True if the value is zero.
  constexpr bool is_zero() const noexcept { return raw_ == 0; }
  /// -1, 0 or +1 by the sign of the value.
  constexpr int signum() const noexcept { return raw_ > 0 ? 1 : (raw_ < 0 ? -1 : 0); }

  /// Exact unary plus.
  constexpr fixed operator+() const noexcept { return *this; }

  /// a << n: value times 2^n, cast back into this format (Q, O) as sc_fixed's a <<= n; n < 0 shifts right.
  constexpr fixed operator<<(int n) const noexcept { return shifted(n); }
  /// a >> n: value divided by 2^n, cast back into this format (Q, O) as sc_fixed's a >>= n.
  constexpr fixed operator>>(int n) const noexcept { return shifted(-n); }
  /// In-place left shift (cast into this format).
  constexpr fixed& operator<<=(int n) noexcept { return *this = shifted(n); }
  /// In-place right shift (cast into this format).
  constexpr fixed& operator>>=(int n) noexcept { return *this = shifted(-n); }

  /// a += b: exact sum cast into this format.
  template <class T>
  constexpr fixed& operator+=(const T& b) noexcept { return *this = fixed(*this + b); }
  /// a -= b: exact difference cast into this format.
  template <class T>
  constexpr fixed& operator-=(const T& b) noexcept { return *this = fixed(*this - b); }
  /// a *= b: exact product cast into this format.
  template <class T>
  constexpr fixed& operator*=(const T& b) noexcept { return *this = fixed(*this * b); }

  /// Casts x into this format and reports the flags (implementation of fx::cast_report).
  template <int W2, int I2, bool S2, Quant Q2, Ovf O2>
  static constexpr auto cast_from(const fixed<W2, I2, S2, Q2, O2>& x) noexcept {
    using Src = fixed<W2, I2, S2, Q2, O2>;
    using R = detail::int_for_t<Src::format.fits64() && format.fits64()>;
    return cast_raw<R>(static_cast<R>(x.raw()), Src::frac_bits, format, W2 + (S2 ? 0 : 1));
  }

 private:
  using cast_int = detail::int_for_t<format.fits64()>;

  static constexpr fixed make(raw_type raw) noexcept {
    fixed f;
    f.raw_ = raw;
    return f;
  }
  template <std::integral T>
  static constexpr cast_out<i128> from_integer(T v) noexcept {
    return cast_raw<i128>(static_cast<i128>(v), 0, format);
  }
  constexpr fixed shifted(int n) const noexcept {
    using R = detail::int_for_t<format.fits64()>;
    return make(static_cast<raw_type>(cast_raw<R>(static_cast<R>(raw_), frac_bits - n, format, W + (S ? 0 : 1)).raw));
  }

  raw_type raw_ = 0;
};

/// Signed fixed-point type (sc_fixed<W, I, Q, O>).
template <int W, int I, Quant Q = TRN, Ovf O = WRAP>
using sfixed = fixed<W, I, true, Q, O>;
/// Unsigned fixed-point type (sc_ufixed<W, I, Q, O>).
template <int W, int I, Quant Q = TRN, Ovf O = WRAP>
using ufixed = fixed<W, I, false, Q, O>;

/// A cast result with what the cast did (value plus overflowed / rounded / invalid).
template <class T>
struct report {
  T value;           ///< the cast value
  cast_flags flags;  ///< what the cast did
};

/// True for any fx::fixed instantiation.
template <class T>
inline constexpr bool is_fixed_v = false;
template <int W, int I, bool S, Quant Q, Ovf O>
inline constexpr bool is_fixed_v<fixed<W, I, S, Q, O>> = true;
/// Concept: an fx::fixed type.
template <class T>
concept Fixed = is_fixed_v<std::remove_cvref_t<T>>;

namespace detail {

/// Mantissa of x aligned to frac fraction bits, in R (exact; caller guarantees it fits).
template <class R, Fixed X>
[[gnu::always_inline]] constexpr R align(const X& x, int frac) noexcept {
  return shl(static_cast<R>(x.raw()), frac - X::frac_bits);
}
}  // namespace detail

/// Casts x into format T (T's quantization, then T's overflow mode).
template <Fixed T, Fixed X>
constexpr T cast(const X& x) noexcept {
  return T(x);
}

/// Casts x into format T and reports whether it rounded or overflowed (for sticky status bits).
template <Fixed T, Fixed X>
constexpr report<T> cast_report(const X& x) noexcept {
  const auto r = T::cast_from(x);
  return report<T>{T::from_raw_exact(static_cast<typename T::raw_type>(r.raw)), r.flags};
}

template <int W, int I, bool S, Quant Q, Ovf O>
constexpr auto fixed<W, I, S, Q, O>::from_double_report(double d) noexcept {
  const auto r = from_double_raw<cast_int>(d, format);
  return report<fixed>{make(static_cast<raw_type>(r.raw)), r.flags};
}

/// Exact sum; format add_format(A, B).
template <Fixed A, Fixed B>
constexpr auto operator+(const A& a, const B& b) noexcept {
  constexpr Format rf = add_format(A::format, B::format);
  static_assert(rf.fits128(), "fx: exact sum exceeds 128 bits; cast an operand first");
  using T = fixed<rf.w, rf.i, rf.is_signed>;
  using R = detail::int_for_t<rf.fits64()>;
  return T::from_raw_exact(static_cast<typename T::raw_type>(detail::align<R>(a, rf.frac()) +
                                                             detail::align<R>(b, rf.frac())));
}

/// Exact difference; format sub_format(A, B) (always signed).
template <Fixed A, Fixed B>
constexpr auto operator-(const A& a, const B& b) noexcept {
  constexpr Format rf = sub_format(A::format, B::format);
  static_assert(rf.fits128(), "fx: exact difference exceeds 128 bits; cast an operand first");
  using T = fixed<rf.w, rf.i, rf.is_signed>;
  using R = detail::int_for_t<rf.fits64()>;
  return T::from_raw_exact(static_cast<typename T::raw_type>(detail::align<R>(a, rf.frac()) -
                                                             detail::align<R>(b, rf.frac())));
}

/// Exact product; format mul_format(A, B) (W1 + W2 bits, I1 + I2 integer bits).
template <Fixed A, Fixed B>
constexpr auto operator*(const A& a, const B& b) noexcept {
  constexpr Format rf = mul_format(A::format, B::format);
  static_assert(rf.fits128(), "fx: exact product exceeds 128 bits (127 unsigned); cast an operand first");
  using T = fixed<rf.w, rf.i, rf.is_signed>;
  using R = detail::int_for_t<rf.fits64()>;
  return T::from_raw_exact(static_cast<typename T::raw_type>(static_cast<R>(a.raw()) * static_cast<R>(b.raw())));
}

/// Exact negation; format neg_format(A) (signed, one more bit).
template <Fixed A>
constexpr auto operator-(const A& a) noexcept {
  constexpr Format rf = neg_format(A::format);
  static_assert(rf.fits128(), "fx: negation exceeds 128 bits");
  using T = fixed<rf.w, rf.i, rf.is_signed>;
  using R = detail::int_for_t<rf.fits64()>;
  return T::from_raw_exact(static_cast<typename T::raw_type>(-static_cast<R>(a.raw())));
}

/// Exact absolute value; format abs_format(A).
template <Fixed A>
constexpr auto abs(const A& a) noexcept {
  constexpr Format rf = abs_format(A::format);
  using T = fixed<rf.w, rf.i, rf.is_signed>;
  using R = detail::int_for_t<rf.fits64()>;
  const R v = static_cast<R>(a.raw());
  return T::from_raw_exact(static_cast<typename T::raw_type>(v < 0 ? -v : v));
}

/// Exact scaling by 2^N: same bits, integer bits moved by N (free; no rounding or overflow possible).
template <int N, Fixed A>
constexpr auto scale2(const A& a) noexcept {
  using T = fixed<A::width, A::int_bits + N, A::is_signed>;
  return T::from_raw_exact(static_cast<typename T::raw_type>(a.raw()));
}

/// Exact three-way comparison of values of any two formats.
template <Fixed A, Fixed B>
constexpr std::strong_ordering operator<=>(const A& a, const B& b) noexcept {
  constexpr Format cf = common_format(A::format, B::format);
  static_assert(cf.fits128(), "fx: formats too far apart to compare exactly in 128 bits");
  using R = detail::int_for_t<cf.fits64()>;
  return detail::align<R>(a, cf.frac()) <=> detail::align<R>(b, cf.frac());
}

/// Exact equality of values of any two formats.
template <Fixed A, Fixed B>
constexpr bool operator==(const A& a, const B& b) noexcept {
  return (a <=> b) == 0;
}

}  // namespace wf::fx
