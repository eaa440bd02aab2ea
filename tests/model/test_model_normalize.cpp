// Normalization of random vectors against v/|v|; the zero vector.
#include "model/datapath/normalize.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace wf::model {
namespace {

TEST(ModelNormalize, RandomVectorsWithinBound) {
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int k = 0; k < 300000; ++k) {
    const int bits = 1 + static_cast<int>(rng() % 31);
    std::uniform_int_distribution<std::int64_t> d(-(std::int64_t{1} << bits) + 1, (std::int64_t{1} << bits) - 1);
    const std::array<std::int64_t, 3> v = {d(rng), d(rng), d(rng)};
    const auto n = normalize<3>(v);
    const double len = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
    if (len == 0.0) {
      ASSERT_TRUE(n.zero);
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      const double e = std::fabs(std::ldexp(double(n.v[i]), -fmts::Unit::F) - v[i] / len);
      worst = std::max(worst, e);
    }
  }
  std::printf("normalize worst component error %.3e (bound %.1e)\n", worst, kNormalizeErrorBound);
  EXPECT_LE(worst, kNormalizeErrorBound);
}

// The knob IsqrtNewtonSteps (formats.def): one step less than the chip's 3 costs three decades of isqrt
// precision; a sample of mantissas (every one: test_model_isqrt_exhaustive, label slow).
TEST(ModelNormalize, TwoNewtonStepsAreCoarserThanThree) {
  constexpr std::uint32_t kLo = 1u << (fmts::IsqrtMant::F - 2);
  constexpr std::uint32_t kHi = 1u << fmts::IsqrtMant::F;
  constexpr std::uint32_t kStride = 97;  // ~520 000 of the 50 M mantissas
  double worst[2] = {0.0, 0.0};
  for (std::uint32_t m = kLo; m < kHi; m += kStride) {
    const double r = std::sqrt(std::ldexp(static_cast<double>(m), -fmts::IsqrtMant::F));
    for (const int steps : {2, 3}) {
      const double y = std::ldexp(static_cast<double>(isqrt_mant(m, steps)), -fmts::IsqrtY::F);
      worst[steps - 2] = std::fmax(worst[steps - 2], std::fabs(y * r - 1.0));
    }
  }
  std::printf("isqrt worst relative error (sample): 2 steps %.3e, 3 steps %.3e\n", worst[0], worst[1]);
  EXPECT_LE(worst[0], isqrt_rel_error_bound(2));
  EXPECT_LE(worst[1], isqrt_rel_error_bound(3));
  EXPECT_GT(worst[0], 100.0 * isqrt_rel_error_bound(3));
  EXPECT_EQ(isqrt_mant(kLo + 12345), isqrt_mant(kLo + 12345, kIsqrtNewtonSteps));
}

TEST(ModelNormalize, ExtremeAndZeroVectors) {
  const auto z = normalize<4>({0, 0, 0, 0});
  EXPECT_TRUE(z.zero);
  const std::int64_t m = -(std::int64_t{1} << 31);
  // The chip's Unit and Newton steps: 1e-8 (what they reach, tighter than the bound); a coarser formats
  // set: its bound.
  const double tol = fmts::Unit::F >= 30 && kIsqrtNewtonSteps >= 3 ? 1e-8 : kNormalizeErrorBound;
  const auto big = normalize<4>({m, m, m, m});
  for (const std::int64_t c : big.v) EXPECT_NEAR(std::ldexp(double(c), -fmts::Unit::F), -0.5, tol);
  const auto one = normalize<3>({1, 0, 0});
  EXPECT_NEAR(std::ldexp(double(one.v[0]), -fmts::Unit::F), 1.0, tol);
}

}  // namespace
}  // namespace wf::model
