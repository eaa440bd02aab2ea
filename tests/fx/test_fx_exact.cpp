// Exactness of wide sums and products (up to 128 bits) against Boost.Multiprecision cpp_int / cpp_rational.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_int.hpp>
#include <random>

#include "model/fx/fx.hpp"

namespace wf::fx {
namespace {

namespace mp = boost::multiprecision;

/// A 128-bit integer as cpp_int.
mp::cpp_int big(i128 v) {
  const bool neg = v < 0;
  const u128 m = neg ? -static_cast<u128>(v) : static_cast<u128>(v);
  mp::cpp_int r = static_cast<std::uint64_t>(m >> 64);
  r <<= 64;
  r += static_cast<std::uint64_t>(m);
  return neg ? mp::cpp_int(-r) : r;
}

/// The exact value raw * 2^-frac as a rational.
mp::cpp_rational value(i128 raw, int frac) {
  mp::cpp_int one = 1;
  return frac >= 0 ? mp::cpp_rational(big(raw), one << frac) : mp::cpp_rational(big(raw) << -frac, 1);
}

template <class T>
mp::cpp_rational value(const T& x) {
  return value(static_cast<i128>(x.raw()), T::frac_bits);
}

template <class T>
T random_value(std::mt19937_64& rng) {
  return T::from_raw(static_cast<std::int64_t>(rng()));
}

template <class A, class B>
void check_pair(std::mt19937_64& rng, int n) {
  for (int k = 0; k < n; ++k) {
    A a = random_value<A>(rng);
    B b = random_value<B>(rng);
    if (k == 0) a = A::max(), b = B::max();
    if (k == 1) a = A::min(), b = B::min();
    if (k == 2) a = A::min(), b = B::max();
    const auto va = value(a);
    const auto vb = value(b);
    EXPECT_EQ(value(a * b), va * vb);
    if constexpr (add_format(A::format, B::format).fits128()) {
      EXPECT_EQ(value(a + b), va + vb);
      EXPECT_EQ(value(a - b), va - vb);
      EXPECT_EQ((a < b), (va < vb));
      EXPECT_EQ((a == b), (va == vb));
    }
    EXPECT_EQ(value(-a), -va);
    if constexpr (mul_format(A::format, B::format).w + 2 <= 64) {
      const auto p = a * b;  // chained exact expression: (a*b) + (a*b) - b stays exact
      EXPECT_EQ(value(p + p - b), va * vb * 2 - vb);
    }
    const dyn dp = dyn(a) * dyn(b);
    EXPECT_EQ(value(dp.raw(), dp.format().frac()), va * vb);
  }
}

TEST(FxExact, WideProductsAndSums) {
  std::mt19937_64 rng(42);
  check_pair<sfixed<64, 3>, sfixed<64, 17>>(rng, 2000);
  check_pair<sfixed<64, -4>, sfixed<64, 68>>(rng, 2000);
  check_pair<ufixed<64, 1>, sfixed<64, 1>>(rng, 2000);
  check_pair<ufixed<63, 0>, ufixed<64, 64>>(rng, 2000);
  check_pair<sfixed<33, 1>, ufixed<47, 20>>(rng, 2000);
  check_pair<sfixed<2, 1>, sfixed<64, 64>>(rng, 2000);
  check_pair<sfixed<20, 3>, ufixed<24, 5>>(rng, 2000);
}

TEST(FxExact, ProductFormatGrows) {
  using A = sfixed<64, 3>;
  using B = sfixed<64, 17>;
  using P = decltype(A() * B());
  static_assert(P::width == 128 && P::int_bits == 20 && P::is_signed);
  using S = decltype(A() + B());
  static_assert(S::int_bits == 18 && S::frac_bits == 61);
  using D = decltype(ufixed<8, 4>() - ufixed<8, 4>());
  static_assert(D::is_signed && D::int_bits == 5 && D::width == 9);
  // The most negative product of two signed 64-bit values is exact: (-2^63)^2 = 2^126.
  const auto sq = A::min() * A::min();
  EXPECT_EQ(value(sq), value(A::min()) * value(A::min()));
}

TEST(FxExact, CastOfWideProductMatchesRationalRounding) {
  std::mt19937_64 rng(7);
  using A = sfixed<64, 2>;
  using T = sfixed<32, 3, RND_CONV, SAT>;
  for (int k = 0; k < 5000; ++k) {
    const auto a = random_value<A>(rng);
    const auto b = random_value<A>(rng);
    const auto p = a * b;
    const T t = p;
    // Reference: round-half-even of the exact rational at 2^-29, then saturate.
    const mp::cpp_rational v = value(p) * mp::cpp_rational(mp::cpp_int(1) << T::frac_bits);
    mp::cpp_int fl = mp::numerator(v) / mp::denominator(v);
    if (fl * mp::denominator(v) > mp::numerator(v)) fl -= 1;  // floor for negatives
    const mp::cpp_rational rem = v - mp::cpp_rational(fl);
    mp::cpp_int r = fl;
    if (rem > mp::cpp_rational(1, 2) || (rem == mp::cpp_rational(1, 2) && (fl & 1) != 0)) r += 1;
    const mp::cpp_int hi = (mp::cpp_int(1) << 31) - 1;
    const mp::cpp_int lo = -(mp::cpp_int(1) << 31);
    if (r > hi) r = hi;
    if (r < lo) r = lo;
    EXPECT_EQ(big(t.raw()), r);
  }
}

}  // namespace
}  // namespace wf::fx
