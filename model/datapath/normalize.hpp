#pragma once
// Bit-level inverse square root and vector normalization (docs/model.md, "Nonlinear step").
// Algorithm: argument scaled by an even power of two into [1/4, 1)
// (IsqrtMant, 26 bits, rounded half up, saturated below 1), 24-entry seed table on its top 5 bits, IsqrtNewtonSteps
// (formats.def knob, 3 for the chip) Newton steps y <- y * (3 - m*y^2) / 2 in IsqrtY with half-up rounding after every product.
// Error bound, proven exhaustively over every IsqrtMant value (tests/model/test_model_isqrt_exhaustive.cpp):
//   |y * sqrt(m) - 1| <= kIsqrtRelErrorBound.
#include "model/formats/cast.hpp"

#include <array>
#include <cstdint>

namespace wf::model {

/// Seed table, entry k for m in [(k+8)/32, (k+9)/32): round(2^14 * 2 / (sqrt(lo) + sqrt(hi))), IsqrtSeed.
inline constexpr std::array<std::uint16_t, 24> kIsqrtSeeds = {
    31803, 30080, 28610, 27337, 26220, 25229, 24343, 23544, 22819, 22157, 21550, 20990,
    20472, 19990, 19540, 19120, 18726, 18355, 18005, 17674, 17362, 17065, 16783, 16514};
/// Number of seed-table index bits taken from the top of IsqrtMant.
inline constexpr int kIsqrtSeedBits = 5;
/// Table index = top kIsqrtSeedBits of the mantissa minus this (the mantissa is >= 1/4).
inline constexpr unsigned kIsqrtSeedFirst = 8;
/// Newton iterations after the seed: the formats set's knob IsqrtNewtonSteps (formats.def; docs/model.md, "Knobs").
inline constexpr int kIsqrtNewtonSteps = knobs::IsqrtNewtonSteps;
/// Proven bound on the relative error of isqrt_mant with `steps` Newton steps, 1 .. 4 (the knob's range;
/// exhaustive test, which measured 1.31e-3, 2.58e-6, 2.77e-9, 2.71e-9: from 3 steps on, IsqrtY's
/// roundings and not the iteration limit it).
constexpr double isqrt_rel_error_bound(int steps) {
  return steps <= 1 ? 1.4e-3 : steps == 2 ? 2.7e-6 : 4.0e-9;
}
/// Proven bound on the relative error of isqrt_mant (exhaustive test).
inline constexpr double kIsqrtRelErrorBound = isqrt_rel_error_bound(kIsqrtNewtonSteps);
/// 2^e for the bounds below (std::ldexp is not constexpr).
constexpr double pow2(int e) { return e >= 0 ? (e == 0 ? 1.0 : 2.0 * pow2(e - 1)) : 0.5 * pow2(e + 1); }
/// Unit LSBs relative to the chip's (Unit F = 30): the bounds' Unit rounding terms scale with it.
inline constexpr double kUnitLsbScale = pow2(30 - fmts::Unit::F);
/// Bound on | |normalize(v)| - 1 |: argument rounding to IsqrtMant (2^-25 relative at m = 1/4, halved
/// by the square root: 1.5e-8) plus kIsqrtRelErrorBound plus the Unit roundings (2.0e-8 for the chip).
inline constexpr double kNormalizeMagnitudeBound = 1.5e-8 + kIsqrtRelErrorBound + 1.0e-9 * kUnitLsbScale;
/// Bound on each component's error against v/|v| (magnitude bound plus half-LSB roundings of Unit; 2.2e-8).
inline constexpr double kNormalizeErrorBound = kNormalizeMagnitudeBound + 2.0e-9 * kUnitLsbScale;

/// Inverse square root of a mantissa m = mant * 2^-24 in [1/4, 1): returns y ~ 1/sqrt(m), IsqrtY raw.
std::int64_t isqrt_mant(std::uint32_t mant);
/// isqrt_mant with `steps` Newton steps instead of the set's kIsqrtNewtonSteps (what a set with another
/// IsqrtNewtonSteps computes; for the precision test of the knob).
std::int64_t isqrt_mant(std::uint32_t mant, int steps);

/// Result of normalize(): unit vector (Unit raw) and whether the input was the zero vector.
template <int N>
struct Normalized {
  std::array<std::int64_t, N> v{};  ///< v / |v| in Unit (all zero when `zero`)
  bool zero = false;                ///< the input was the zero vector
};

/// Normalizes an integer vector (any common scale; every |v_i| < 2^31): returns v/|v| in Unit.
/// The zero vector returns zeros with `zero` set; the caller decides what that means.
template <int N>
Normalized<N> normalize(const std::array<std::int64_t, N>& v);

/// normalize(a) and normalize(b) at once, bit for bit the same results; their Newton steps interleave,
/// which roughly halves the latency of two independent normalizations.
template <int N>
std::array<Normalized<N>, 2> normalize_pair(const std::array<std::int64_t, N>& a, const std::array<std::int64_t, N>& b);

extern template Normalized<3> normalize<3>(const std::array<std::int64_t, 3>& v);
extern template Normalized<4> normalize<4>(const std::array<std::int64_t, 4>& v);
extern template std::array<Normalized<3>, 2> normalize_pair<3>(const std::array<std::int64_t, 3>& a,
                                                               const std::array<std::int64_t, 3>& b);

}  // namespace wf::model
