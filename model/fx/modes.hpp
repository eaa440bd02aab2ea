// Quantization and overflow modes with SystemC's names and meanings (sc_q_mode / sc_o_mode, n_bits = 0).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace wf::fx {

/// Quantization (rounding) mode applied when a cast drops fraction bits; same meaning as SystemC's SC_*.
/// The numeric codes are part of the chip specification: the SV package exports them (Quant<Name>) and
/// wf_fx_resize.sv decodes them, so they must never be renumbered.
enum class Quant : std::uint8_t {
  TRN = 0,          ///< truncate toward minus infinity (floor); SystemC default
  RND = 1,          ///< round to nearest, ties toward plus infinity
  RND_CONV = 2,     ///< round to nearest, ties to even (convergent)
  TRN_ZERO = 3,     ///< truncate toward zero
  RND_ZERO = 4,     ///< round to nearest, ties toward zero
  RND_MIN_INF = 5,  ///< round to nearest, ties toward minus infinity
  RND_INF = 6,      ///< round to nearest, ties away from zero
};

/// Overflow mode applied when a cast's (quantized) value lies outside the target range.
/// Numeric codes as for Quant: exported to the SV package (Ovf<Name>), never renumbered.
enum class Ovf : std::uint8_t {
  WRAP = 0,      ///< keep the low W bits (two's complement wrap-around, SystemC SC_WRAP with n_bits = 0); default
  SAT = 1,       ///< saturate to the format's max or min
  SAT_SYM = 2,   ///< signed: saturate to +max / -max (min itself overflows to -max); unsigned: as SAT
  SAT_ZERO = 3,  ///< replace an overflowing value by zero
};

inline constexpr Quant TRN = Quant::TRN;                  ///< shorthand for Quant::TRN
inline constexpr Quant TRN_ZERO = Quant::TRN_ZERO;        ///< shorthand for Quant::TRN_ZERO
inline constexpr Quant RND = Quant::RND;                  ///< shorthand for Quant::RND
inline constexpr Quant RND_ZERO = Quant::RND_ZERO;        ///< shorthand for Quant::RND_ZERO
inline constexpr Quant RND_MIN_INF = Quant::RND_MIN_INF;  ///< shorthand for Quant::RND_MIN_INF
inline constexpr Quant RND_INF = Quant::RND_INF;          ///< shorthand for Quant::RND_INF
inline constexpr Quant RND_CONV = Quant::RND_CONV;        ///< shorthand for Quant::RND_CONV
inline constexpr Ovf WRAP = Ovf::WRAP;                    ///< shorthand for Ovf::WRAP
inline constexpr Ovf SAT = Ovf::SAT;                      ///< shorthand for Ovf::SAT
inline constexpr Ovf SAT_ZERO = Ovf::SAT_ZERO;            ///< shorthand for Ovf::SAT_ZERO
inline constexpr Ovf SAT_SYM = Ovf::SAT_SYM;              ///< shorthand for Ovf::SAT_SYM

/// Every quantization mode, for sweeps and tests, in code order (all_quant[k] has code k).
inline constexpr Quant all_quant[] = {TRN, RND, RND_CONV, TRN_ZERO, RND_ZERO, RND_MIN_INF, RND_INF};
/// Every overflow mode, for sweeps and tests, in code order (all_ovf[k] has code k).
inline constexpr Ovf all_ovf[] = {WRAP, SAT, SAT_SYM, SAT_ZERO};

namespace detail {
template <class Mode, std::size_t N>
constexpr bool codes_are_indices(const Mode (&modes)[N]) {
  for (std::size_t k = 0; k < N; ++k)
    if (static_cast<std::size_t>(modes[k]) != k) return false;
  return true;
}
}  // namespace detail
// The codes are 0 .. count-1 so that SV can loop over them (wf_formats_pkg::QuantCount, OvfCount).
static_assert(detail::codes_are_indices(all_quant) && detail::codes_are_indices(all_ovf));

/// The mode's SystemC-style name without the SC_ prefix, e.g. "RND_CONV".
constexpr std::string_view name(Quant q) noexcept {
  switch (q) {
    case TRN: return "TRN";
    case TRN_ZERO: return "TRN_ZERO";
    case RND: return "RND";
    case RND_ZERO: return "RND_ZERO";
    case RND_MIN_INF: return "RND_MIN_INF";
    case RND_INF: return "RND_INF";
    case RND_CONV: return "RND_CONV";
  }
  return "?";
}

/// The mode's SystemC-style name without the SC_ prefix, e.g. "SAT_SYM".
constexpr std::string_view name(Ovf o) noexcept {
  switch (o) {
    case WRAP: return "WRAP";
    case SAT: return "SAT";
    case SAT_ZERO: return "SAT_ZERO";
    case SAT_SYM: return "SAT_SYM";
  }
  return "?";
}

/// Parses a quantization mode name ("RND_CONV", optional "SC_" prefix); nullopt if unknown.
constexpr std::optional<Quant> parse_quant(std::string_view s) noexcept {
  if (s.starts_with("SC_")) s.remove_prefix(3);
  for (Quant q : all_quant)
    if (name(q) == s) return q;
  return std::nullopt;
}

/// Parses an overflow mode name ("SAT", optional "SC_" prefix); nullopt if unknown.
constexpr std::optional<Ovf> parse_ovf(std::string_view s) noexcept {
  if (s.starts_with("SC_")) s.remove_prefix(3);
  for (Ovf o : all_ovf)
    if (name(o) == s) return o;
  return std::nullopt;
}

}  // namespace wf::fx
