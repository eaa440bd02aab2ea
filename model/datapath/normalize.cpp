// Bit-level inverse square root and normalization; the operation sequence is docs/model.md's.
#include "model/datapath/normalize.hpp"

#include "model/datapath/cast_sites.hpp"

#include <bit>

namespace wf::model {

namespace {
constexpr int kMantF = fmts::IsqrtMant::F;  // 26
constexpr int kYF = fmts::IsqrtY::F;        // 29
}  // namespace

std::int64_t isqrt_mant(std::uint32_t mant) {
  const unsigned idx = (mant >> (kMantF - kIsqrtSeedBits)) - kIsqrtSeedFirst;
  std::int64_t y = std::int64_t{kIsqrtSeeds[idx % kIsqrtSeeds.size()]} << (kYF - fmts::IsqrtSeed::F);
  const std::int64_t m = mant;
  // Every temporary lies in (0, 4) (IsqrtY), so these casts never clip (the exhaustive test compares
  // with plain half-up shifts); their status is not a chip status bit.
  std::uint32_t st = 0;
  for (int k = 0; k < kIsqrtNewtonSteps; ++k) {
    const std::int64_t s = site::IsqrtMy::apply(m * y, st, 0);                                // m*y ~ sqrt(m)
    const std::int64_t u = site::IsqrtYY::apply(s * y, st, 0);                                // m*y^2 ~ 1
    const std::int64_t h = site::IsqrtHalf::apply(3 * (std::int64_t{1} << kYF) - u, st, 0);  // (3 - u) / 2
    y = site::IsqrtYY::apply(y * h, st, 0);                                                   // y (3 - m y^2) / 2
  }
  return y;
}

template <int N>
Normalized<N> normalize(const std::array<std::int64_t, N>& v) {
  static_assert(N <= kNormMaxN);
  Normalized<N> out;
  // Each square of a 32-bit component is exact in int64; four of them can reach 2^64, so sum in 128 bits.
  u128 x = 0;
  for (const std::int64_t c : v) x += static_cast<u128>(static_cast<std::uint64_t>(c * c));
  if (x == 0) {
    out.zero = true;
    return out;
  }
  const auto hi = static_cast<std::uint64_t>(x >> 64);
  const int p = hi != 0 ? 64 + static_cast<int>(std::bit_width(hi))
                        : static_cast<int>(std::bit_width(static_cast<std::uint64_t>(x)));
  const int s = (p + 1) / 2;  // x / 4^s in [1/4, 1)
  // mant = x / 4^s in IsqrtMant, rounded half up; saturates to 1 - 2^-26 when x / 4^s rounds up to 1.
  std::uint32_t st = 0;  // neither the saturation nor the casts below are chip status bits
  constexpr u128 kSmall = u128{1} << (kNormSmallBits - 1);
  const auto mant = static_cast<std::uint32_t>(
      x < kSmall ? site::NormMantSmall::apply(static_cast<std::int64_t>(x), 2 * s, st, 0)
                 : site::NormMant::apply(static_cast<i128>(x), 2 * s, st, 0));
  const std::int64_t y = isqrt_mant(mant);
  // |v_i| <= |v| < 2^s, so no cast below can clip.
  for (int i = 0; i < N; ++i) {
    // v_i / 2^s in Unit (|.| <= 1), rounded half up; then times y ~ 2^s / |v|.
    const std::int64_t scaled = site::NormScale::apply(v[i], s, st, 0);
    out.v[i] = site::NormOut::apply(scaled * y, st, 0);
  }
  return out;
}

template Normalized<3> normalize<3>(const std::array<std::int64_t, 3>& v);
template Normalized<4> normalize<4>(const std::array<std::int64_t, 4>& v);

}  // namespace wf::model
