// Differential test machinery: fx::fixed and fx::dyn against SystemC sc_fix/sc_ufix for one format
// shape, every quantization mode x every overflow mode (cast, + - *, negation, abs, shifts, comparisons).
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "model/fx/fx.hpp"
#include "tests/fx/sc_ref.hpp"

namespace wf::fx::test {

/// Counts one comparison and reports a failure with context.
#define WF_FX_CHECK(cond, ctx)                                  \
  do {                                                          \
    ++::wf::fx::test::check_count();                            \
    if (!(cond)) ADD_FAILURE() << #cond << " | " << (ctx);      \
  } while (0)

/// True if v is a mantissa of format f.
inline bool fits(i128 v, const Format& f) { return detail::wrap_bits(v, f.w, f.is_signed) == v; }

/// Random mantissa of format f with a random magnitude (so small and large values both appear).
inline i128 random_raw(const Format& f, std::mt19937_64& rng) {
  const int bits = 1 + static_cast<int>(rng() % static_cast<unsigned>(f.w));
  const u128 r = (static_cast<u128>(rng()) << 64) | rng();
  const u128 mask = bits >= 128 ? ~u128(0) : ((u128(1) << bits) - 1);
  i128 v = static_cast<i128>(r & mask);
  if (f.is_signed && (rng() & 1U)) v = static_cast<i128>(-static_cast<u128>(v));  // modular: no overflow
  return detail::wrap_bits(v, f.w, f.is_signed);
}

/// Source mantissas for casting src -> dst: src extremes, dst boundaries (min, max, +-1 LSB), exact
/// half-LSB ties and their neighbours, and n_random random values; all within src's range.
inline std::vector<i128> cast_sources(const Format& src, const Format& dst, std::mt19937_64& rng, int n_random) {
  std::vector<i128> out;
  auto push = [&](i128 v) {
    if (fits(v, src)) out.push_back(v);
  };
  const i128 smin = detail::min_raw<i128>(src);
  const i128 smax = detail::max_raw<i128>(src);
  for (i128 v : {i128(0), i128(1), i128(-1), i128(2), i128(-2), smin, smin + 1, smax, smax - 1}) push(v);
  const i128 dmin = detail::min_raw<i128>(dst);
  const i128 dmax = detail::max_raw<i128>(dst);
  std::vector<i128> ks = {dmin - 1, dmin, dmin + 1, -2, -1, 0, 1, 2, 3, dmax - 1, dmax, dmax + 1, -dmax, -dmax - 1};
  for (int n = 0; n < 6; ++n) ks.push_back(random_raw(dst, rng));
  const int d = src.frac() - dst.frac();
  for (i128 k : ks) {
    const i128 mag = k < 0 ? -k : k;
    if (d > 0 && d < 126) {
      if (mag >= (i128(1) << (126 - d))) continue;
      const i128 unit = i128(1) << d;
      const i128 half = unit >> 1;
      for (i128 off : {i128(0), half, half - 1, half + 1, i128(1), i128(-1), -half, unit - 1}) push(k * unit + off);
    } else if (d <= 0) {
      const int sh = -d;
      const i128 q = sh >= 127 ? (k < 0 ? -1 : 0) : (k >> sh);
      for (i128 off : {i128(-1), i128(0), i128(1)}) push(q + off);
    }
  }
  for (int n = 0; n < n_random; ++n) push(random_raw(src, rng));
  return out;
}

/// Doubles for converting into dst: 0, +-LSB, half-LSB ties, range limits and beyond, tiny/huge, random.
inline std::vector<double> double_sources(const Format& dst, std::mt19937_64& rng, int n_random) {
  const double lsb = std::ldexp(1.0, -dst.frac());
  const double mx = detail::max_raw<i128>(dst) * lsb;
  const double mn = static_cast<double>(detail::min_raw<i128>(dst)) * lsb;
  std::vector<double> v = {0.0, -0.0, lsb, -lsb, lsb / 2, -lsb / 2, 1.5 * lsb, -1.5 * lsb, 2.5 * lsb, -2.5 * lsb,
                           lsb / 4, -lsb / 4, 0.75 * lsb, -0.75 * lsb, mx, mn, mx + lsb / 2, mn - lsb / 2,
                           mx + lsb, mn - lsb, 2 * mx, 2 * mn - lsb, 5e-324, -5e-324, 1e300, -1e300,
                           std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::min(), 1.0, -1.0, 0.5, -0.5};
  std::uniform_int_distribution<int> e(-dst.frac() - 6, dst.i + 6);
  for (int n = 0; n < n_random; ++n) {
    const double m = static_cast<double>(rng() >> 11) * 0x1p-53;  // [0, 1)
    double x = std::ldexp(m, e(rng));
    if (rng() & 1U) x = -x;
    v.push_back(x);
    const auto k = static_cast<double>(static_cast<std::int64_t>(rng() % 2001) - 1000);
    v.push_back((k + 0.5) * lsb);  // exact ties near zero
  }
  return v;
}

/// Modes of combination index m (0..27).
constexpr Quant quant_of(std::size_t m) { return all_quant[m / 4]; }
constexpr Ovf ovf_of(std::size_t m) { return all_ovf[m % 4]; }

/// Sources of one kind (one source format) with their exact SystemC values.
struct source_set {
  Format fmt;
  std::vector<i128> raw;
  std::vector<sc_dt::sc_fxval> sc;
};

/// Sources of format src for casting into dst, with their exact SystemC values.
source_set make_sources(const Format& src, const Format& dst, std::mt19937_64& rng, int n_random);

/// What the template type produced for one cast: result bits, flags, and whether plain assignment agreed.
struct tmpl_cast_out {
  std::uint64_t bits;
  cast_flags flags;
  bool assign_agrees;
};
/// Template-path cast of one source mantissa (type-erased so the checking loop is compiled once).
using tmpl_cast_fn = tmpl_cast_out (*)(i128 raw);
/// Template-path conversion of one double.
using tmpl_double_fn = tmpl_cast_out (*)(double d);
/// Template-path shifts of one mantissa by n: bits of x << n and x >> n.
using tmpl_shift_fn = std::pair<std::uint64_t, std::uint64_t> (*)(i128 raw, int n);

template <class T, class Src>
tmpl_cast_out tmpl_cast(i128 raw) {
  const auto x = Src::from_raw_exact(static_cast<typename Src::raw_type>(raw));
  const auto rep = cast_report<T>(x);
  const T assigned = x;
  return {rep.value.bits(), rep.flags, assigned.raw() == rep.value.raw()};
}

template <class T>
tmpl_cast_out tmpl_double(double d) {
  const auto rep = T::from_double_report(d);
  return {rep.value.bits(), rep.flags, T(d).raw() == rep.value.raw()};
}

template <class T>
std::pair<std::uint64_t, std::uint64_t> tmpl_shift(i128 raw, int n) {
  const T x = T::from_raw_exact(static_cast<typename T::raw_type>(raw));
  return {(x << n).bits(), (x >> n).bits()};
}

/// Casts every source into dst via the template (f) and via dyn, and into SystemC; compares bits and flags.
void check_casts(const source_set& src, sc_num& ref, tmpl_cast_fn f);
/// Converts every double into dst via the template (f), dyn and SystemC; compares bits and flags.
void check_doubles(const std::vector<double>& ds, sc_num& ref, tmpl_double_fn f);
/// Shifts random values of dst (value shift, cast back) via template (f), dyn and SystemC.
void check_shifts(sc_num& ref, tmpl_shift_fn f, std::mt19937_64& rng);

/// Every cast/shift check for T = fixed<shape, mode m>.
template <int FW, int FI, bool FS, std::size_t M, class SA, class SB, class SC, class SD>
void check_mode(const std::array<const source_set*, 4>& src, const std::vector<double>& ds, std::mt19937_64& rng) {
  using T = fixed<FW, FI, FS, quant_of(M), ovf_of(M)>;
  sc_num ref(T::format);
  check_casts(*src[0], ref, &tmpl_cast<T, SA>);
  check_casts(*src[1], ref, &tmpl_cast<T, SB>);
  check_casts(*src[2], ref, &tmpl_cast<T, SC>);
  check_casts(*src[3], ref, &tmpl_cast<T, SD>);
  check_doubles(ds, ref, &tmpl_double<T>);
  check_shifts(ref, &tmpl_shift<T>, rng);
}

/// An exact result as mantissa and fraction bits (plus its format for the dyn comparison).
struct exact_val {
  i128 raw = 0;
  Format fmt{};
  bool valid = false;  ///< false if the operation was not instantiated (product wider than 127 bits)
};

template <class T>
exact_val ev(const T& x) {
  return {static_cast<i128>(x.raw()), T::format, true};
}

/// Everything the template type computes for one operand pair (type-erased for the checking loop).
struct ops_out {
  exact_val sum, diff, prod, neg, abs_a;
  bool lt, le, gt, ge, eq, ne, reflexive;
  double a_double;
};
/// Template-path operations on one operand pair.
using tmpl_ops_fn = ops_out (*)(i128 a, i128 b);

template <class A, class B>
ops_out tmpl_ops(i128 ar, i128 br) {
  const A a = A::from_raw_exact(static_cast<typename A::raw_type>(ar));
  const B b = B::from_raw_exact(static_cast<typename B::raw_type>(br));
  ops_out o{};
  o.sum = ev(a + b);
  o.diff = ev(a - b);
  if constexpr (mul_format(A::format, B::format).fits128()) o.prod = ev(a * b);
  o.neg = ev(-a);
  o.abs_a = ev(abs(a));
  o.lt = a < b;
  o.le = a <= b;
  o.gt = a > b;
  o.ge = a >= b;
  o.eq = a == b;
  o.ne = a != b;
  o.reflexive = a == a && !(a < a) && (a <=> a) == 0;
  o.a_double = a.to_double();
  return o;
}

/// Exact + - *, negation, abs, comparisons and to_double of operand pairs (a of fa, b of fb) via the
/// template (f) and dyn, against SystemC sc_fxval arithmetic.
void check_ops(const Format& fa, const Format& fb, const std::vector<i128>& av, const std::vector<i128>& bv,
               tmpl_ops_fn f);

/// Values for op tests of format f: extremes, zero, +-1 LSB, then random (n in all).
std::vector<i128> op_values(const Format& f, std::mt19937_64& rng, int n);

/// Number of random source values per source kind and target shape.
inline constexpr int n_random_sources = 64;
/// Number of random doubles per target shape (two doubles each).
inline constexpr int n_random_doubles = 40;
/// Number of operand pairs per op test.
inline constexpr int n_op_pairs = 400;

/// Runs every check for one shape <FW, FI, FS>: all 28 mode combinations plus exact ops.
template <int FW, int FI, bool FS, std::size_t... M>
void check_shape(std::index_sequence<M...>) {
  using T0 = fixed<FW, FI, FS>;
  constexpr Format f0 = T0::format;
  std::mt19937_64 rng(0x5EEDF00DULL ^ (static_cast<std::uint64_t>(FW) << 16) ^
                      (static_cast<std::uint64_t>(FI + 100) << 32) ^ (FS ? 1U : 0U));
  // Source kinds: a 64-bit signed value with 3 extra integer bits; the exact product of two T0 values;
  // the exact sum of two T0 values; a 24-bit value of the other signedness and 5 fewer integer bits.
  using SA = fixed<64, FI + 3, true>;
  constexpr Format pf = mul_format(f0, f0);
  using SB = std::conditional_t<pf.fits128(), fixed<(pf.fits128() ? pf.w : 127), pf.i, pf.is_signed>,
                                fixed<127, pf.i, false>>;
  using SC = decltype(T0() + T0());
  using SD = fixed<24, FI - 5, !FS>;
  const source_set a = make_sources(SA::format, f0, rng, n_random_sources);
  const source_set b = make_sources(SB::format, f0, rng, n_random_sources);
  const source_set c = make_sources(SC::format, f0, rng, n_random_sources);
  const source_set d = make_sources(SD::format, f0, rng, n_random_sources);
  const std::array<const source_set*, 4> src = {&a, &b, &c, &d};
  const auto ds = double_sources(f0, rng, n_random_doubles);
  (check_mode<FW, FI, FS, M, SA, SB, SC, SD>(src, ds, rng), ...);

  using U = fixed<(FW < 32 ? FW + 3 : 32), FI - 2, !FS>;
  check_ops(T0::format, T0::format, op_values(T0::format, rng, n_op_pairs), op_values(T0::format, rng, n_op_pairs),
            &tmpl_ops<T0, T0>);
  check_ops(T0::format, U::format, op_values(T0::format, rng, n_op_pairs), op_values(U::format, rng, n_op_pairs),
            &tmpl_ops<T0, U>);
  check_ops(U::format, T0::format, op_values(U::format, rng, n_op_pairs / 4),
            op_values(T0::format, rng, n_op_pairs / 4), &tmpl_ops<U, T0>);
}

/// Runs check_shape for shape <FW, FI, FS> over all 28 mode combinations.
template <int FW, int FI, bool FS>
void run_shape() {
  check_shape<FW, FI, FS>(std::make_index_sequence<28>{});
}

/// A shape of the differential tests: FW bits, FI integer bits (the signedness is the test's).
template <int FW, int FI>
struct Shape {};

/// Runs run_shape for every listed shape, each with signedness FS, in order.
template <bool FS, int... FW, int... FI>
void run_shapes(Shape<FW, FI>...) {
  (run_shape<FW, FI, FS>(), ...);
}

}  // namespace wf::fx::test
