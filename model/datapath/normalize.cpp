// Bit-level inverse square root and normalization; the operation sequence is docs/model.md's.
#include "model/datapath/normalize.hpp"

#include "model/datapath/cast_sites.hpp"

#include <bit>

namespace wf::model {

// The helpers below are forced inline: as calls they would serialize the two Newton chains of
// normalize_pair (the compiler's heuristics keep them out of line).
namespace {
constexpr int kMantF = fmts::IsqrtMant::F;  // 26
constexpr int kYF = fmts::IsqrtY::F;        // 29
/// A valid mantissa (1/4) run through the Newton steps in place of a zero vector's, result unused.
constexpr std::uint32_t kIdleMant = 1u << (kMantF - 2);

/// Seed of step 4: the table entry for the mantissa's top bits, in IsqrtY.
[[gnu::always_inline]] inline std::int64_t seed_of(std::uint32_t mant) {
  const unsigned idx = (mant >> (kMantF - kIsqrtSeedBits)) - kIsqrtSeedFirst;
  return std::int64_t{kIsqrtSeeds[idx % kIsqrtSeeds.size()]} << (kYF - fmts::IsqrtSeed::F);
}

/// One Newton step of step 5, y <- y (3 - m y^2) / 2. Every temporary lies in (0, 4) (IsqrtY), so these
/// casts never clip (the exhaustive test compares with plain half-up shifts); no chip status bit.
[[gnu::always_inline]] inline std::int64_t newton(std::int64_t m, std::int64_t y) {
  std::uint32_t st = 0;
  const std::int64_t s = site::IsqrtMy::apply(m * y, st, 0);                                // m*y ~ sqrt(m)
  const std::int64_t u = site::IsqrtYY::apply(s * y, st, 0);                                // m*y^2 ~ 1
  const std::int64_t h = site::IsqrtHalf::apply(3 * (std::int64_t{1} << kYF) - u, st, 0);  // (3 - u) / 2
  return site::IsqrtYY::apply(y * h, st, 0);                                                // y (3 - m y^2) / 2
}

/// IsqrtY's quantization into 64 bits: the same RND rounding as IsqrtY with no saturation in reach.
constexpr fx::Format kYWide{64, 64 - kYF, true, fx::RND, fx::SAT};

/// The cast of table site Site with IsqrtY's rounding into kYWide (no saturation).
template <class Site>
[[gnu::always_inline]] inline std::int64_t wide(std::int64_t v) {
  return fx::cast_raw<std::int64_t>(v, Site::from_lo, kYWide, Site::src_bits).raw;
}

/// newton() without IsqrtY's saturation on the critical path: the same roundings into kYWide, and `ok`
/// cleared when a temporary lies outside IsqrtY, i.e. when the saturating cast would have clipped. While
/// ok stays set every cast of newton() would have returned the same value, so the results are equal.
[[gnu::always_inline]] inline std::int64_t newton_fast(std::int64_t m, std::int64_t y, bool& ok) {
  constexpr std::int64_t kLo = fmts::IsqrtY::info.min_raw();
  constexpr std::int64_t kHi = fmts::IsqrtY::info.max_raw();
  const auto in_y = [](std::int64_t v) { return v >= kLo && v <= kHi; };
  const std::int64_t s = wide<site::IsqrtMy>(m * y);
  const std::int64_t u = wide<site::IsqrtYY>(s * y);
  const std::int64_t h = wide<site::IsqrtHalf>(3 * (std::int64_t{1} << kYF) - u);
  const std::int64_t yn = wide<site::IsqrtYY>(y * h);
  ok = ok & in_y(s) & in_y(u) & in_y(h) & in_y(yn);  // no branches: the check is off the critical path
  return yn;
}

/// Steps 1-3 of normalize: the scale exponent s and the IsqrtMant mantissa of x = |v|^2.
struct Scale {
  std::uint32_t mant = kIdleMant;  ///< x / 4^s in IsqrtMant (kIdleMant for the zero vector)
  int s = 0;                       ///< x / 4^s in [1/4, 1)
  bool zero = true;                ///< x = 0
};

template <int N>
[[gnu::always_inline]] inline Scale scale_of(const std::array<std::int64_t, N>& v) {
  static_assert(N <= kNormMaxN);
  // Each square of a 32-bit component is exact in int64; four of them can reach 2^64, so sum in 128 bits.
  u128 x = 0;
  for (const std::int64_t c : v) x += static_cast<u128>(static_cast<std::uint64_t>(c * c));
  Scale out;
  if (x == 0) return out;
  const auto hi = static_cast<std::uint64_t>(x >> 64);
  const int p = hi != 0 ? 64 + static_cast<int>(std::bit_width(hi))
                        : static_cast<int>(std::bit_width(static_cast<std::uint64_t>(x)));
  out.s = (p + 1) / 2;
  out.zero = false;
  // mant = x / 4^s in IsqrtMant, rounded half up; saturates to 1 - 2^-26 when x / 4^s rounds up to 1.
  std::uint32_t st = 0;  // the saturation is part of the algorithm, not a chip status bit
  constexpr u128 kSmall = u128{1} << (kNormSmallBits - 1);
  out.mant = static_cast<std::uint32_t>(
      x < kSmall ? site::NormMantSmall::apply(static_cast<std::int64_t>(x), 2 * out.s, st, 0)
                 : site::NormMant::apply(static_cast<i128>(x), 2 * out.s, st, 0));
  return out;
}

/// Step 6: n_i = (v_i / 2^s in Unit) * y, or the zero result.
template <int N>
[[gnu::always_inline]] inline Normalized<N> finish(const std::array<std::int64_t, N>& v, const Scale& sc,
                                                   std::int64_t y) {
  Normalized<N> out;
  out.zero = sc.zero;
  if (sc.zero) return out;
  std::uint32_t st = 0;  // |v_i| <= |v| < 2^s, so no cast below can clip
  for (int i = 0; i < N; ++i) {
    const std::int64_t scaled = site::NormScale::apply(v[i], sc.s, st, 0);  // rounded half up
    out.v[i] = site::NormOut::apply(scaled * y, st, 0);
  }
  return out;
}
}  // namespace

std::int64_t isqrt_mant(std::uint32_t mant, int steps) {
  const std::int64_t seed = seed_of(mant);
  bool ok = true;
  std::int64_t y = seed;
  for (int k = 0; k < steps; ++k) y = newton_fast(mant, y, ok);
  if (!ok) {  // a temporary would have clipped (no mantissa does, see the exhaustive test): the exact steps
    y = seed;
    for (int k = 0; k < steps; ++k) y = newton(mant, y);
  }
  return y;
}

std::int64_t isqrt_mant(std::uint32_t mant) { return isqrt_mant(mant, kIsqrtNewtonSteps); }

template <int N>
Normalized<N> normalize(const std::array<std::int64_t, N>& v) {
  const Scale sc = scale_of<N>(v);
  return finish<N>(v, sc, sc.zero ? 0 : isqrt_mant(sc.mant));
}

template <int N>
std::array<Normalized<N>, 2> normalize_pair(const std::array<std::int64_t, N>& a,
                                            const std::array<std::int64_t, N>& b) {
  const Scale sa = scale_of<N>(a);
  const Scale sb = scale_of<N>(b);
  // The two Newton chains are independent; one loop lets the CPU overlap their multiply latencies.
  std::int64_t ya = seed_of(sa.mant);
  std::int64_t yb = seed_of(sb.mant);
  bool ok = true;
  for (int k = 0; k < kIsqrtNewtonSteps; ++k) {
    ya = newton_fast(sa.mant, ya, ok);
    yb = newton_fast(sb.mant, yb, ok);
  }
  if (!ok) {  // as in isqrt_mant: redo with the saturating steps
    ya = isqrt_mant(sa.mant);
    yb = isqrt_mant(sb.mant);
  }
  return {finish<N>(a, sa, ya), finish<N>(b, sb, yb)};
}

template Normalized<3> normalize<3>(const std::array<std::int64_t, 3>& v);
template Normalized<4> normalize<4>(const std::array<std::int64_t, 4>& v);
template std::array<Normalized<3>, 2> normalize_pair<3>(const std::array<std::int64_t, 3>& a,
                                                        const std::array<std::int64_t, 3>& b);

}  // namespace wf::model
