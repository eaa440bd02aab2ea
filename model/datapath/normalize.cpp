// Bit-level inverse square root and normalization; the operation sequence is docs/model.md's.
#include "model/datapath/normalize.hpp"

#include <bit>

namespace wf::model {

namespace {
constexpr int kMantF = fmts::IsqrtMant::F;  // 26
constexpr int kYF = fmts::IsqrtY::F;        // 29
constexpr int kUnitF = fmts::Unit::F;       // 30
}  // namespace

/// Half-up rounding right shift of an int64 whose result cannot clip (all isqrt temporaries lie in
/// (0, 4) in IsqrtY, proven by the exhaustive test); equals cast<IsqrtY, F + s> bit for bit.
constexpr std::int64_t rnd(std::int64_t v, int s) { return (v + (std::int64_t{1} << (s - 1))) >> s; }

std::int64_t isqrt_mant(std::uint32_t mant) {
  const unsigned idx = (mant >> (kMantF - kIsqrtSeedBits)) - kIsqrtSeedFirst;
  std::int64_t y = std::int64_t{kIsqrtSeeds[idx % kIsqrtSeeds.size()]} << (kYF - fmts::IsqrtSeed::F);
  const std::int64_t m = mant;
  for (int k = 0; k < kIsqrtNewtonSteps; ++k) {
    const std::int64_t s = rnd(m * y, kMantF);            // m*y ~ sqrt(m), IsqrtY
    const std::int64_t u = rnd(s * y, kYF);               // m*y^2 ~ 1, IsqrtY
    const std::int64_t h = rnd(3 * (std::int64_t{1} << kYF) - u, 1);  // (3 - u) / 2, IsqrtY
    y = rnd(y * h, kYF);                                  // y * (3 - m*y^2) / 2
  }
  return y;
}

template <int N>
Normalized<N> normalize(const std::array<std::int64_t, N>& v) {
  Normalized<N> out;
  u128 x = 0;
  for (const std::int64_t c : v) x += static_cast<u128>(i128{c} * c);
  if (x == 0) {
    out.zero = true;
    return out;
  }
  const auto hi = static_cast<std::uint64_t>(x >> 64);
  const int p = hi != 0 ? 128 - std::countl_zero(hi) : 64 - std::countl_zero(static_cast<std::uint64_t>(x));
  const int s = (p + 1) / 2;  // x / 4^s in [1/4, 1)
  // mant = x / 4^s in IsqrtMant, rounded half up; saturates to 1 - 2^-26 when x / 4^s rounds up to 1.
  std::uint32_t ignore = 0;
  const auto mant = static_cast<std::uint32_t>(
      cast<fmts::IsqrtMant, fmts::IsqrtMant::F>(shift_round(static_cast<i128>(x), 2 * s - kMantF, Quant::RND), ignore, 0));
  const std::int64_t y = isqrt_mant(mant);
  std::uint32_t st = 0;  // |v_i| <= |v| < 2^s, so no cast below can clip
  for (int i = 0; i < N; ++i) {
    // v_i / 2^s in Unit (|.| <= 1), rounded half up; then times y ~ 2^s / |v|.
    const std::int64_t scaled = cast<fmts::Unit, kUnitF>(shift_round(i128{v[i]} * (i128{1} << kUnitF), s, Quant::RND), st, 0);
    out.v[i] = cast<fmts::Unit, kUnitF + kYF>(i128{scaled} * y, st, 0);
  }
  return out;
}

template Normalized<3> normalize<3>(const std::array<std::int64_t, 3>& v);
template Normalized<4> normalize<4>(const std::array<std::int64_t, 4>& v);

}  // namespace wf::model
