// Inverse square root: proof of the error bound by exhaustion over every IsqrtMant value in [1/4, 1)
// (50 M arguments; label slow).
#include "model/datapath/normalize.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace wf::model {
namespace {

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

}  // namespace
}  // namespace wf::model
