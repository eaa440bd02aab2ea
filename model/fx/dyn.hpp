// wf::fx::dyn: the runtime-format twin of fx::fixed, for word-length sweeps without recompilation.
// It calls the same cast_raw / from_double_raw and format rules as the template, so both agree bit for bit.
#pragma once

#include <compare>
#include <cstdint>
#include <stdexcept>

#include "model/fx/convert.hpp"
#include "model/fx/fixed.hpp"
#include "model/fx/format.hpp"
#include "model/fx/quantize.hpp"
#include "model/fx/wide.hpp"

namespace wf::fx {

/// A fixed-point value whose format is a runtime Format (W 1..64 for user formats, exact results up to
/// 128 bits). Semantics are fx::fixed's: exact + - *, casts apply the target format's modes.
/// Throws std::domain_error when an operation's exact result would exceed 128 bits or a format is invalid.
class dyn {
 public:
  /// Zero in a 1-bit signed format.
  constexpr dyn() noexcept = default;

  /// Any fx::fixed value, exactly (same format and modes).
  template <int W, int I, bool S, Quant Q, Ovf O>
  constexpr explicit dyn(const fixed<W, I, S, Q, O>& x) noexcept
      : raw_(static_cast<i128>(x.raw())), fmt_(fixed<W, I, S, Q, O>::format) {}

  /// Converts a double into fmt (exact value, fmt.q then fmt.o; NaN/inf as fx::fixed); flags optional.
  static dyn from_double(double d, const Format& fmt, cast_flags* flags = nullptr) {
    check_user(fmt);
    const auto r = from_double_raw<i128>(d, fmt);
    if (flags != nullptr) *flags = r.flags;
    return dyn(r.raw, fmt);
  }
  /// Builds a value of fmt from raw bits (the low fmt.w bits, two's complement if signed).
  static dyn from_raw(std::int64_t bits, const Format& fmt) {
    check_user(fmt);
    return dyn(detail::wrap_bits(static_cast<i128>(bits), fmt.w, fmt.is_signed), fmt);
  }
  /// Builds a value from a mantissa already in fmt's range (exact formats up to 128 bits; no check).
  static dyn from_raw_exact(i128 raw, const Format& fmt) {
    if (!fmt.fits128()) throw std::domain_error("fx::dyn: format wider than 128 bits");
    return dyn(raw, fmt);
  }

  /// Casts into fmt (fmt.q, then fmt.o), reporting what happened in *flags if given.
  dyn cast(const Format& fmt, cast_flags* flags = nullptr) const {
    check_user(fmt);
    const auto r = cast_raw<i128>(raw_, fmt_.frac(), fmt, signed_bits());
    if (flags != nullptr) *flags = r.flags;
    return dyn(r.raw, fmt);
  }
  /// Casts into the fixed type T (same result as fx::cast<T>).
  template <Fixed T>
  constexpr T to_fixed(cast_flags* flags = nullptr) const noexcept {
    const auto r = cast_raw<i128>(raw_, fmt_.frac(), T::format, signed_bits());
    if (flags != nullptr) *flags = r.flags;
    return T::from_raw_exact(static_cast<typename T::raw_type>(r.raw));
  }

  /// The format (shape and modes).
  constexpr const Format& format() const noexcept { return fmt_; }
  /// The mantissa: value = raw() * 2^-format().frac().
  constexpr i128 raw() const noexcept { return raw_; }
  /// The low W bits as an unsigned pattern (W <= 64).
  constexpr std::uint64_t bits() const noexcept {
    const auto u = static_cast<std::uint64_t>(raw_);
    return fmt_.w >= 64 ? u : (u & ((std::uint64_t(1) << fmt_.w) - 1));
  }
  /// The value as a double (nearest, ties to even, beyond 53 significant bits).
  constexpr double to_double() const noexcept { return to_double_raw(raw_, fmt_.frac()); }

  /// Value shifted by n bits (n < 0: right), cast back into this format (as fx::fixed::operator<<).
  dyn operator<<(int n) const { return dyn(cast_raw<i128>(raw_, fmt_.frac() - n, fmt_, signed_bits()).raw, fmt_); }
  /// Value shifted right by n bits, cast back into this format.
  dyn operator>>(int n) const { return *this << -n; }

  /// Exact sum (format add_format).
  friend dyn operator+(const dyn& a, const dyn& b) {
    const Format rf = checked(add_format(a.fmt_, b.fmt_));
    return dyn(a.aligned(rf.frac()) + b.aligned(rf.frac()), rf);
  }
  /// Exact difference (format sub_format).
  friend dyn operator-(const dyn& a, const dyn& b) {
    const Format rf = checked(sub_format(a.fmt_, b.fmt_));
    return dyn(a.aligned(rf.frac()) - b.aligned(rf.frac()), rf);
  }
  /// Exact product (format mul_format).
  friend dyn operator*(const dyn& a, const dyn& b) {
    const Format rf = checked(mul_format(a.fmt_, b.fmt_));
    return dyn(a.raw_ * b.raw_, rf);
  }
  /// Exact negation (format neg_format).
  friend dyn operator-(const dyn& a) { return dyn(-a.raw_, checked(neg_format(a.fmt_))); }
  /// Exact absolute value (format abs_format).
  friend dyn abs(const dyn& a) { return dyn(a.raw_ < 0 ? -a.raw_ : a.raw_, checked(abs_format(a.fmt_))); }

  /// Exact three-way comparison of the values.
  friend std::strong_ordering operator<=>(const dyn& a, const dyn& b) {
    const Format cf = checked(common_format(a.fmt_, b.fmt_));
    return a.aligned(cf.frac()) <=> b.aligned(cf.frac());
  }
  /// Exact value equality (formats may differ).
  friend bool operator==(const dyn& a, const dyn& b) { return (a <=> b) == 0; }

 private:
  constexpr dyn(i128 raw, const Format& fmt) noexcept : raw_(raw), fmt_(fmt) {}

  static void check_user(const Format& f) {
    if (!f.valid_user()) throw std::domain_error("fx::dyn: word length must be 1..64");
  }
  static Format checked(const Format& f) {
    if (!f.fits128()) throw std::domain_error("fx::dyn: exact result exceeds 128 bits; cast an operand first");
    return f;
  }
  constexpr int signed_bits() const noexcept { return fmt_.w + (fmt_.is_signed ? 0 : 1); }
  i128 aligned(int frac) const noexcept { return detail::shl(raw_, frac - fmt_.frac()); }

  i128 raw_ = 0;
  Format fmt_{};
};

}  // namespace wf::fx
