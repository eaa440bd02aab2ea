#pragma once
// The table of every cast the datapath performs (cast_sites.def): each entry is a type site::<Name> whose
// apply() is the only way the blocks cast, so the table the differential test runs against SystemC
// (tests/model/test_model_casts_systemc.cpp) is the datapath's own list of casts.
#include "model/formats/cast.hpp"
#include "model/formats/formats.hpp"

#include <bit>
#include <cassert>
#include <concepts>
#include <cstdint>

namespace wf::model {

/// Word length of format Fmt, bits.
template <class Fmt>
inline constexpr int W = Fmt::info.w;
/// Fraction bits of format Fmt.
template <class Fmt>
inline constexpr int F = Fmt::F;

/// Bits of the exact product of an a-bit and a b-bit two's-complement value.
constexpr int prod_bits(int a, int b) { return a + b; }
/// Bits of the exact sum of n terms, each of at most max(a, b) bits (two's complement).
constexpr int sum_bits(int a, int b, int n) {
  return (a > b ? a : b) + static_cast<int>(std::bit_width(static_cast<unsigned>(n - 1)));
}

/// normalize(): largest vector length N and component width (|v_i| < 2^(kNormInW-1)).
inline constexpr int kNormMaxN = 4;
/// normalize(): component word length, bits.
inline constexpr int kNormInW = 32;
/// normalize(): largest scale exponent s, from x = sum v_i^2 < 2^(2 kNormMaxShift).
inline constexpr int kNormMaxShift = (sum_bits(prod_bits(kNormInW, kNormInW), 0, kNormMaxN) + 1) / 2;

/// normalize(): a sum of squares below 2^(kNormSmallBits-1) is cast in 64 bits (site NormMantSmall); its
/// scale 2s is then at most kNormSmallBits.
inline constexpr int kNormSmallBits = 62;

/// One cast of the datapath: an exact source of at most SrcBits bits (two's complement) with FromLo..FromHi
/// fraction bits, cast into To with To's modes (cast<To, From, SrcBits>).
template <class To, int FromLo, int FromHi, int SrcBits>
struct CastSite {
  using to = To;                              ///< target format
  static constexpr int from_lo = FromLo;      ///< smallest source fraction bits
  static constexpr int from_hi = FromHi;      ///< largest source fraction bits
  static constexpr int src_bits = SrcBits;    ///< source word length bound, bits
  using raw = exact_t<SrcBits>;               ///< the integer type the source must be computed in

  /// True for the source types a block may pass: raw, or int128 when a narrower formats set (a sweep point)
  /// makes raw int64 while the block computes the source in 128 bits (it fits SrcBits <= 64 bits).
  template <class V>
  static constexpr bool kAccepted = std::same_as<V, raw> || (std::same_as<V, i128> && std::same_as<raw, std::int64_t>);

  /// Casts v (FromLo fraction bits) into To; a clip ORs bit into status.
  template <class V>
    requires(kAccepted<V> && FromLo == FromHi)
  static constexpr std::int64_t apply(V v, std::uint32_t& status, std::uint32_t bit) {
    return cast<To, FromLo, SrcBits>(static_cast<raw>(v), status, bit);
  }
  /// Casts v with `from` fraction bits (FromLo <= from <= FromHi) into To; a clip ORs bit into status.
  template <class V>
    requires kAccepted<V>
  static constexpr std::int64_t apply(V v, int from, std::uint32_t& status, std::uint32_t bit) {
    assert(from >= FromLo && from <= FromHi);
    return cast<To, FromLo, SrcBits>(static_cast<raw>(v), status, bit, from);
  }
};

/// The datapath's casts, by name (cast_sites.def).
namespace site {
#define WF_CAST_SITE(N, TO, FROM_LO, FROM_HI, BITS, WHERE) using N = CastSite<fmts::TO, FROM_LO, FROM_HI, BITS>;
#include "model/datapath/cast_sites.def"
#undef WF_CAST_SITE
}  // namespace site

}  // namespace wf::model
