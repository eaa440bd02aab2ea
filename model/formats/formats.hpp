#pragma once
// Every fixed-point format, register and status bit of the capsule datapath, generated from the single
// definitions in formats.def, registers.def and status.def (docs/model.md). The quantization and overflow
// modes are fx's (model/fx/modes.hpp): one enum, one set of numeric codes for the model, fx and the RTL.
#include "model/fx/format.hpp"
#include "model/fx/modes.hpp"

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string_view>

// The build may compile an alternative formats set (a word-length sweep point): the CMake option
// WF_FORMATS_DEF names its file and defines WF_FORMATS_DEF_FILE for the model library and its users (docs/model.md,
// "Alternative formats"). It must hold the same formats, in the same order, as formats.def.

namespace wf::model {

/// Quantization mode of a cast (SystemC names and fx's numeric codes).
using Quant = fx::Quant;
/// Overflow mode of a cast (SystemC names and fx's numeric codes). SAT clips to [min, max]; SAT_SYM to [-max, max].
using Ovf = fx::Ovf;

/// One fixed-point format, sc_fixed<W, I, Q, O> (or sc_ufixed when not signed).
struct FormatInfo {
  const char* name;   ///< name used in the model, the SV package and the docs
  int w;              ///< total bits
  int i;              ///< integer bits, sign included (may be negative or exceed w)
  bool is_signed;     ///< two's complement when true
  Quant quant;        ///< rounding applied when bits are dropped
  Ovf ovf;            ///< behaviour when the value does not fit
  const char* unit;   ///< physical unit of the real value
  const char* what;   ///< which quantity it carries
  /// Fraction bits: real value = raw * 2^-f.
  constexpr int f() const { return w - i; }
  /// Largest raw value.
  constexpr std::int64_t max_raw() const {
    return is_signed ? (std::int64_t{1} << (w - 1)) - 1 : (std::int64_t{1} << w) - 1;
  }
  /// Smallest raw value (SAT; SAT_SYM uses -max_raw()).
  constexpr std::int64_t min_raw() const {
    if (!is_signed) return 0;
    return ovf == Ovf::SAT_SYM ? -max_raw() : -(std::int64_t{1} << (w - 1));
  }
  /// The same format as fx's runtime value, for fx::cast_raw.
  constexpr fx::Format fx() const { return fx::Format{w, i, is_signed, quant, ovf}; }
};

/// One type per format, carrying its FormatInfo at compile time: fmts::Quat::info, fmts::Quat::F ...
namespace fmts {
#define WF_FORMAT(N, W, I, S, Q, O, U, D)                                               \
  struct N {                                                                            \
    static constexpr FormatInfo info{#N, W, I, S != 0, Quant::Q, Ovf::O, U, D};         \
    static constexpr int F = (W) - (I);                                                 \
  };
#ifdef WF_FORMATS_DEF_FILE
#include WF_FORMATS_DEF_FILE
#else
#include "model/formats/formats.def"
#endif
#undef WF_FORMAT
}  // namespace fmts

#ifdef WF_FORMATS_DEF_FILE
/// The names of formats.def, in its order: an alternative set must define exactly these.
inline constexpr const char* kBaseFormatNames[] = {
#define WF_FORMAT(N, W, I, S, Q, O, U, D) #N,
#include "model/formats/formats.def"
#undef WF_FORMAT
};
#endif

/// All formats, in definition order (for the SV generator, the docs and the record).
inline constexpr FormatInfo kFormats[] = {
#define WF_FORMAT(N, W, I, S, Q, O, U, D) fmts::N::info,
#ifdef WF_FORMATS_DEF_FILE
#include WF_FORMATS_DEF_FILE
#else
#include "model/formats/formats.def"
#endif
#undef WF_FORMAT
};

#ifdef WF_FORMATS_DEF_FILE
/// True when the alternative set names the formats of formats.def, in the same order.
constexpr bool same_names_as_base() {
  if (std::size(kFormats) != std::size(kBaseFormatNames)) return false;
  for (std::size_t k = 0; k < std::size(kFormats); ++k) {
    if (std::string_view(kFormats[k].name) != kBaseFormatNames[k]) return false;
  }
  return true;
}
static_assert(same_names_as_base(), "WF_FORMATS_DEF: the alternative set must define the formats of "
                                    "model/formats/formats.def, in the same order (only widths and modes change)");
#endif

/// One knob: an integer of the datapath that is not a format (formats.def WF_KNOB; docs/model.md, "Knobs").
struct KnobInfo {
  const char* name;  ///< name used in the model and the SV package (wf_formats_pkg::Name)
  int value;         ///< the compiled set's value
  int lo;            ///< smallest legal value
  int hi;            ///< largest legal value
  const char* what;  ///< what it counts
};

/// One constant per knob, the compiled set's value: knobs::IsqrtNewtonSteps ...
namespace knobs {
#define WF_KNOB(N, V, LO, HI, D)                                                        \
  inline constexpr int N = (V);                                                         \
  static_assert((V) >= (LO) && (V) <= (HI), "formats.def: knob " #N " outside [" #LO ", " #HI "]");
#ifdef WF_FORMATS_DEF_FILE
#include WF_FORMATS_DEF_FILE
#else
#include "model/formats/formats.def"
#endif
#undef WF_KNOB
}  // namespace knobs

/// All knobs of the compiled set, in definition order.
inline constexpr KnobInfo kKnobs[] = {
#define WF_KNOB(N, V, LO, HI, D) {#N, V, LO, HI, D},
#ifdef WF_FORMATS_DEF_FILE
#include WF_FORMATS_DEF_FILE
#else
#include "model/formats/formats.def"
#endif
#undef WF_KNOB
};

#ifdef WF_FORMATS_DEF_FILE
/// The knob names of formats.def, in its order: an alternative set must define exactly these.
inline constexpr const char* kBaseKnobNames[] = {
#define WF_KNOB(N, V, LO, HI, D) #N,
#include "model/formats/formats.def"
#undef WF_KNOB
};
/// True when the alternative set names the knobs of formats.def, in the same order.
constexpr bool same_knobs_as_base() {
  if (std::size(kKnobs) != std::size(kBaseKnobNames)) return false;
  for (std::size_t k = 0; k < std::size(kKnobs); ++k) {
    if (std::string_view(kKnobs[k].name) != kBaseKnobNames[k]) return false;
  }
  return true;
}
static_assert(same_knobs_as_base(), "WF_FORMATS_DEF: the alternative set must define the knobs (WF_KNOB) of "
                                    "model/formats/formats.def, in the same order");
#endif

/// Register addresses of the datapath (registers.def order).
enum class Reg : std::uint8_t {
#define WF_REG(N, FMT, RST, LO, HI, D) N,
#include "model/formats/registers.def"
#undef WF_REG
  Count
};

/// Number of registers.
inline constexpr int kRegCount = static_cast<int>(Reg::Count);

/// One register's description: format, reset value and legal range in real units.
struct RegInfo {
  const char* name;          ///< register name (SV: RegAddr<name>)
  const FormatInfo* format;  ///< its fixed-point format
  double reset;              ///< reset value, real units
  double lo;                 ///< smallest legal value (-1e30: the format's minimum)
  double hi;                 ///< largest legal value (1e30: the format's maximum)
  const char* what;          ///< meaning and unit
};

/// All registers, indexed by Reg.
inline constexpr RegInfo kRegs[] = {
#define WF_REG(N, FMT, RST, LO, HI, D) {#N, &fmts::FMT::info, RST, LO, HI, D},
#include "model/formats/registers.def"
#undef WF_REG
};

/// Sticky status bits (status.def).
namespace sticky {
#define WF_STICKY(N, B, D) inline constexpr std::uint32_t N = 1u << (B);
#define WF_LIVE(N, B, D)
#include "model/formats/status.def"
#undef WF_STICKY
#undef WF_LIVE
}  // namespace sticky

/// Live (per-sample) flag bits (status.def).
namespace live {
#define WF_STICKY(N, B, D)
#define WF_LIVE(N, B, D) inline constexpr std::uint32_t N = 1u << (B);
#include "model/formats/status.def"
#undef WF_STICKY
#undef WF_LIVE
}  // namespace live

/// One status bit's description (for the SV generator and the docs).
struct BitInfo {
  const char* name;  ///< bit name
  int bit;           ///< bit position
  bool sticky;       ///< sticky status (true) or live flag (false)
  const char* what;  ///< meaning
};

/// All status bits.
inline constexpr BitInfo kBits[] = {
#define WF_STICKY(N, B, D) {#N, B, true, D},
#define WF_LIVE(N, B, D) {#N, B, false, D},
#include "model/formats/status.def"
#undef WF_STICKY
#undef WF_LIVE
};

}  // namespace wf::model
