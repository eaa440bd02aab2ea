// Inverse square root: proof of the error bound by exhaustion over every IsqrtMant value in [1/4, 1)
// (50 M arguments; label slow).
#include "model/datapath/normalize.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string_view>

namespace wf::model {
namespace {

/// Independent reference of isqrt_mant (docs/model.md, normalization step 5): plain half-up shifts, no
/// saturation; `in_range` is cleared if a temporary leaves IsqrtY (where the model's casts would clip).
std::int64_t isqrt_reference(std::uint32_t mant, bool& in_range) {
  constexpr int kYF = fmts::IsqrtY::F;
  const auto rnd = [](std::int64_t v, int s) { return (v + (std::int64_t{1} << (s - 1))) >> s; };
  const auto check = [&](std::int64_t v) {
    in_range = in_range && v >= fmts::IsqrtY::info.min_raw() && v <= fmts::IsqrtY::info.max_raw();
    return v;
  };
  const unsigned idx = (mant >> (fmts::IsqrtMant::F - kIsqrtSeedBits)) - kIsqrtSeedFirst;
  std::int64_t y = std::int64_t{kIsqrtSeeds[idx]} << (kYF - fmts::IsqrtSeed::F);
  for (int k = 0; k < kIsqrtNewtonSteps; ++k) {
    const std::int64_t s = check(rnd(std::int64_t{mant} * y, fmts::IsqrtMant::F));
    const std::int64_t u = check(rnd(s * y, kYF));
    const std::int64_t h = check(rnd(3 * (std::int64_t{1} << kYF) - u, 1));
    y = check(rnd(y * h, kYF));
  }
  return y;
}

TEST(ModelNormalize, IsqrtEqualsThePlainShiftReferenceAndNeverClips) {
  // Proves, for every argument, that no IsqrtY cast of the Newton steps clips (so isqrt_mant's fast path,
  // without the saturation, is always the one taken) and that the result is the reference's.
  constexpr std::uint32_t kLo = 1u << (fmts::IsqrtMant::F - 2);
  constexpr std::uint32_t kHi = 1u << fmts::IsqrtMant::F;
  for (std::uint32_t m = kLo; m < kHi; ++m) {
    bool in_range = true;
    const std::int64_t want = isqrt_reference(m, in_range);
    ASSERT_TRUE(in_range) << m;
    ASSERT_EQ(isqrt_mant(m), want) << m;
  }
}

TEST(ModelNormalize, IsqrtBoundHoldsForEveryMantissa) {
  double worst = 0.0;
  std::uint32_t worst_m = 0;
  constexpr std::uint32_t kLo = 1u << (fmts::IsqrtMant::F - 2);
  constexpr std::uint32_t kHi = 1u << fmts::IsqrtMant::F;
  for (std::uint32_t m = kLo; m < kHi; ++m) {
    const std::int64_t yr = isqrt_mant(m);
    ASSERT_TRUE(yr > 0 && yr <= fmts::IsqrtY::info.max_raw());
    const double y = std::ldexp(static_cast<double>(yr), -fmts::IsqrtY::F);
    const double e = std::fabs(y * std::sqrt(std::ldexp(static_cast<double>(m), -fmts::IsqrtMant::F)) - 1.0);
    if (e > worst) {
      worst = e;
      worst_m = m;
    }
  }
  RecordProperty("isqrt_worst_rel_error", std::to_string(worst));
  std::printf("isqrt worst relative error %.3e at mant %u (bound %.1e)\n", worst, worst_m, kIsqrtRelErrorBound);
  EXPECT_LE(worst, kIsqrtRelErrorBound);
}

// The bound of every legal value of the knob IsqrtNewtonSteps (formats.def), so that a formats set with
// other steps has a proven bound too.
TEST(ModelNormalize, IsqrtBoundHoldsForEveryNewtonStepCount) {
  constexpr std::uint32_t kLo = 1u << (fmts::IsqrtMant::F - 2);
  constexpr std::uint32_t kHi = 1u << fmts::IsqrtMant::F;
  for (const KnobInfo& knob : kKnobs) {
    if (std::string_view(knob.name) != "IsqrtNewtonSteps") continue;
    for (int steps = knob.lo; steps <= knob.hi; ++steps) {
      double worst = 0.0;
      for (std::uint32_t m = kLo; m < kHi; ++m) {
        const double y = std::ldexp(static_cast<double>(isqrt_mant(m, steps)), -fmts::IsqrtY::F);
        worst = std::fmax(worst, std::fabs(y * std::sqrt(std::ldexp(static_cast<double>(m), -fmts::IsqrtMant::F)) - 1.0));
      }
      std::printf("isqrt with %d Newton steps: worst relative error %.3e (bound %.1e)\n", steps, worst,
                  isqrt_rel_error_bound(steps));
      EXPECT_LE(worst, isqrt_rel_error_bound(steps)) << steps;
    }
  }
}

}  // namespace
}  // namespace wf::model
