// A fixed-point format (W, I, signedness, modes) as a runtime value, and the exact-result format rules
// shared by the template type and the runtime twin.
#pragma once

#include "model/fx/modes.hpp"

namespace wf::fx {

/// Largest word length of a user format (storage in 64 bits).
inline constexpr int max_user_width = 64;
/// Largest word length of an exact intermediate (sum/product): 128 signed, 127 unsigned bits.
inline constexpr int max_exact_width = 128;

/// A fixed-point format: value = integer mantissa * 2^-(w - i); w total bits, i integer bits
/// (sign included, may be negative or exceed w), plus the modes a cast into this format applies.
struct Format {
  int w = 1;              ///< word length in bits (1..64 for user formats, up to 128 for exact results)
  int i = 1;              ///< integer bits including the sign bit; fraction bits are w - i
  bool is_signed = true;  ///< two's complement if true, unsigned otherwise
  Quant q = TRN;          ///< quantization mode applied by casts into this format
  Ovf o = WRAP;           ///< overflow mode applied by casts into this format

  /// Fraction bits (w - i); the LSB weighs 2^-frac().
  constexpr int frac() const noexcept { return w - i; }
  /// True if the format's values fit a signed 64-bit integer mantissa.
  constexpr bool fits64() const noexcept { return is_signed ? w <= 64 : w <= 63; }
  /// True if the format is representable at all as an exact intermediate (signed <= 128, unsigned <= 127).
  constexpr bool fits128() const noexcept { return w >= 1 && (is_signed ? w <= 128 : w <= 127); }
  /// True if this is a valid user format (1..64 bits).
  constexpr bool valid_user() const noexcept { return w >= 1 && w <= max_user_width; }
  /// Same word layout, ignoring the modes.
  constexpr bool same_shape(const Format& b) const noexcept {
    return w == b.w && i == b.i && is_signed == b.is_signed;
  }
  /// Full equality including modes.
  constexpr bool operator==(const Format&) const = default;
};

namespace detail {
constexpr int imax(int a, int b) noexcept { return a > b ? a : b; }
/// Integer bits a value of format f needs when held in a format of signedness s.
constexpr int int_bits_as(const Format& f, bool s) noexcept { return f.i + ((s && !f.is_signed) ? 1 : 0); }
}  // namespace detail

/// Exact format of a + b: signed if either is; one carry bit over the widest integer part; all fraction bits.
constexpr Format add_format(const Format& a, const Format& b) noexcept {
  const bool s = a.is_signed || b.is_signed;
  const int i = detail::imax(detail::int_bits_as(a, s), detail::int_bits_as(b, s)) + 1;
  const int f = detail::imax(a.frac(), b.frac());
  return Format{i + f, i, s, TRN, WRAP};
}

/// Exact format of a - b: always signed; one bit over the widest integer part (as signed).
constexpr Format sub_format(const Format& a, const Format& b) noexcept {
  const bool both_unsigned = !a.is_signed && !b.is_signed;
  const int i = both_unsigned ? detail::imax(a.i, b.i) + 1
                              : detail::imax(detail::int_bits_as(a, true), detail::int_bits_as(b, true)) + 1;
  const int f = detail::imax(a.frac(), b.frac());
  return Format{i + f, i, true, TRN, WRAP};
}

/// Exact format of a * b: word lengths and integer bits add; signed if either is.
constexpr Format mul_format(const Format& a, const Format& b) noexcept {
  return Format{a.w + b.w, a.i + b.i, a.is_signed || b.is_signed, TRN, WRAP};
}

/// Exact format of -a: signed, one more bit (so -min fits).
constexpr Format neg_format(const Format& a) noexcept { return Format{a.w + 1, a.i + 1, true, TRN, WRAP}; }

/// Exact format of abs(a): as negation for signed formats, unchanged for unsigned ones.
constexpr Format abs_format(const Format& a) noexcept {
  return a.is_signed ? neg_format(a) : Format{a.w, a.i, false, TRN, WRAP};
}

/// Common format that holds both a and b exactly (for comparisons): the subtraction format.
constexpr Format common_format(const Format& a, const Format& b) noexcept { return sub_format(a, b); }

}  // namespace wf::fx
