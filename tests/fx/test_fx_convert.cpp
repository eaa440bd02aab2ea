// Conversion rules (double, raw bits), NaN/inf behaviour, cast flags and constexpr use of fx.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/fx/fx.hpp"

namespace wf::fx {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// constexpr: conversions, arithmetic and casts evaluate at compile time.
static_assert(sfixed<8, 4, RND, SAT>(1.03125).raw() == 17);
static_assert(sfixed<8, 4, TRN, SAT>(100.0) == sfixed<8, 4>::max());
static_assert((sfixed<8, 4>(1.5) * sfixed<8, 4>(2.0)).raw() == 3 * 256);
static_assert(cast<sfixed<4, 2, RND_CONV, SAT>>(sfixed<8, 2>(0.625)).raw() == 2);  // 2.5 LSB -> 2 (even)
static_assert(ufixed<8, 8>(-3.0).raw() == 253);                                 // WRAP modulo 2^8
static_assert(sfixed<8, 4, TRN, SAT_SYM>(-100.0).raw() == -127);                // symmetric saturation

TEST(FxConvert, NanGivesZeroAndInvalid) {
  const auto r = sfixed<16, 4, RND, SAT>::from_double_report(nan);
  EXPECT_EQ(r.value.raw(), 0);
  EXPECT_TRUE(r.flags.invalid);
  EXPECT_FALSE(r.flags.overflowed);
  EXPECT_FALSE(r.flags.rounded);
  cast_flags f;
  EXPECT_EQ(dyn::from_double(-nan, Format{16, 4, true, RND, WRAP}, &f).raw(), 0);
  EXPECT_TRUE(f.invalid);
}

template <Ovf O>
void check_inf(std::int64_t pos, std::int64_t neg) {
  using T = sfixed<8, 4, RND, O>;
  const auto p = T::from_double_report(inf);
  const auto n = T::from_double_report(-inf);
  EXPECT_EQ(p.value.raw(), pos) << name(O);
  EXPECT_EQ(n.value.raw(), neg) << name(O);
  EXPECT_TRUE(p.flags.overflowed && n.flags.overflowed);
  EXPECT_FALSE(p.flags.invalid || n.flags.invalid);
  cast_flags f;
  EXPECT_EQ(dyn::from_double(inf, T::format, &f).raw(), pos);
  EXPECT_TRUE(f.overflowed);
}

TEST(FxConvert, InfinitySaturatesPerOverflowMode) {
  check_inf<SAT>(127, -128);
  check_inf<WRAP>(127, -128);  // wrapping infinity has no value: saturates like SAT
  check_inf<SAT_SYM>(127, -127);
  check_inf<SAT_ZERO>(0, 0);
  EXPECT_EQ((ufixed<8, 4, TRN, SAT>(-inf).raw()), 0);
  EXPECT_EQ((ufixed<8, 4, TRN, SAT>(inf).raw()), 255);
}

TEST(FxConvert, FlagsReportExactlyWhenRoundedOrSaturated) {
  using T = sfixed<8, 4, RND, SAT>;  // LSB 1/16, range [-8, 8 - 1/16]
  using Src = sfixed<16, 8>;         // LSB 1/256
  auto flags_of = [](double v) { return cast_report<T>(Src(v)).flags; };
  EXPECT_EQ(flags_of(1.0), (cast_flags{false, false, false}));
  EXPECT_EQ(flags_of(1.0 + 1.0 / 256), (cast_flags{false, true, false}));
  EXPECT_EQ(flags_of(7.9375), (cast_flags{false, false, false}));          // exactly max
  EXPECT_EQ(flags_of(7.96875), (cast_flags{true, true, false}));           // rounds up past max
  EXPECT_EQ(flags_of(-8.0), (cast_flags{false, false, false}));            // exactly min
  EXPECT_EQ(flags_of(-8.0 - 1.0 / 16), (cast_flags{true, false, false}));  // below min, exact LSB
  EXPECT_EQ((cast_report<sfixed<8, 4, RND, SAT_SYM>>(Src(-8.0)).flags), (cast_flags{true, false, false}));
  sticky_flags st;
  const T a = st.take(cast_report<T>(Src(1.0)));
  EXPECT_FALSE(st.flags().any());
  const T b = st.take(cast_report<T>(Src(100.0)));
  EXPECT_TRUE(st.flags().overflowed);
  EXPECT_EQ(b, T::max());
  st.take(cast_report<T>(a));
  EXPECT_TRUE(st.flags().overflowed);  // sticky
  st.clear();
  EXPECT_FALSE(st.flags().any());
}

TEST(FxConvert, DoubleRoundingUsesExactValue) {
  // 0.1 is slightly above 0.1 in binary: RND_ZERO at 2^-1 steps of 0.05-ties does not matter, but a
  // double just above a tie must round up in every nearest mode.
  using T = sfixed<8, 8, RND_ZERO, SAT>;  // integers
  EXPECT_EQ(T(2.5).raw(), 2);
  EXPECT_EQ(T(std::nextafter(2.5, 3.0)).raw(), 3);
  EXPECT_EQ(T(-2.5).raw(), -2);
  EXPECT_EQ((sfixed<8, 8, RND_CONV>(3.5).raw()), 4);
  EXPECT_EQ((sfixed<8, 8, RND_CONV>(2.5).raw()), 2);
  EXPECT_EQ((sfixed<8, 8, RND_INF>(-2.5).raw()), -3);
  EXPECT_EQ((sfixed<8, 8, RND_MIN_INF>(2.5).raw()), 2);
  EXPECT_EQ((sfixed<8, 8, RND>(-2.5).raw()), -2);
  EXPECT_EQ((sfixed<8, 8, TRN>(-2.5).raw()), -3);
  EXPECT_EQ((sfixed<8, 8, TRN_ZERO>(-2.5).raw()), -2);
  EXPECT_EQ((sfixed<8, 8, RND>(5e-324).raw()), 0);
  EXPECT_EQ((sfixed<8, 8, TRN>(-5e-324).raw()), -1);
}

TEST(FxConvert, RawBitsRoundTrip) {
  using T = sfixed<12, 3>;
  const T x = T::from_raw(0xFFF);  // low 12 bits, two's complement: -1 LSB
  EXPECT_EQ(x.raw(), -1);
  EXPECT_EQ(x.bits(), 0xFFFu);
  EXPECT_EQ(T::from_raw(0x1800).raw(), -2048);  // bit 12 dropped, bit 11 is the sign
  using U = ufixed<64, 0>;
  const U u = U::from_raw(-1);
  EXPECT_EQ(u.bits(), ~std::uint64_t(0));
  EXPECT_GT(u, U::from_raw(0));
  EXPECT_DOUBLE_EQ((sfixed<16, 1>::from_raw(0x4000).to_double()), 0.5);
  const dyn d = dyn::from_raw(0xFFF, T::format);
  EXPECT_EQ(d.raw(), -1);
  EXPECT_EQ(d.bits(), 0xFFFu);
}

TEST(FxConvert, ToDoubleRoundsToNearestBeyond53Bits) {
  using T = sfixed<64, 64>;
  const T x = T::from_raw((std::int64_t(1) << 60) + 1);  // not representable in a double
  EXPECT_EQ(x.to_double(), std::ldexp(1.0, 60));
  EXPECT_EQ((sfixed<64, 1>::min().to_double()), -1.0);
}

TEST(FxConvert, ModeNamesParse) {
  for (Quant q : all_quant) EXPECT_EQ(parse_quant(name(q)), q);
  for (Ovf o : all_ovf) EXPECT_EQ(parse_ovf(name(o)), o);
  EXPECT_EQ(parse_quant("SC_RND_CONV"), RND_CONV);
  EXPECT_FALSE(parse_ovf("SATURATE").has_value());
}

TEST(FxConvert, DynRejectsTooWideResults) {
  const dyn a = dyn::from_double(1.0, Format{64, -4, true, TRN, WRAP});
  const dyn b = dyn::from_double(1.0, Format{64, 68, true, TRN, WRAP});
  EXPECT_THROW((void)(a + b), std::domain_error);
  EXPECT_THROW((void)dyn::from_double(1.0, Format{65, 1, true, TRN, WRAP}), std::domain_error);
}

}  // namespace
}  // namespace wf::fx
