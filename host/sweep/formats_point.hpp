#pragma once
// A word-length sweep point: overrides of some formats (widths, modes), the formats set they make, its
// check against the datapath's format rules (model/formats/rules.hpp), and the formats-set file the
// build compiles for it (cmake -DWF_FORMATS_DEF; docs/model.md, "Alternative formats").
#include "golden/testbed/toml_reader.hpp"
#include "model/formats/formats.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wf::host {

/// One format's changes in a sweep point; an unset field keeps the chip's value.
struct FormatOverride {
  std::string name;                ///< format name, as in model/formats/formats.def
  std::optional<int> w;            ///< total bits
  std::optional<int> i;            ///< integer bits, sign included
  std::optional<model::Quant> quant;  ///< rounding when bits are dropped
  std::optional<model::Ovf> ovf;      ///< behaviour when a value does not fit
};

/// One knob's value in a sweep point (a knob of formats.def, WF_KNOB; docs/model.md, "Knobs").
struct KnobOverride {
  std::string name;  ///< knob name, as in model/formats/formats.def (IsqrtNewtonSteps)
  int value = 0;     ///< its value, within the knob's [lo, hi]
};

/// Everything a `[formats]` table changes: formats (sub-tables) and knobs (integer keys, snake_case).
struct SetOverrides {
  std::vector<FormatOverride> formats;  ///< format changes, in formats.def order
  std::vector<KnobOverride> knobs;      ///< knob changes, in formats.def order
};

/// The TOML key of a knob: its name in snake_case (IsqrtNewtonSteps: isqrt_newton_steps).
std::string knob_key(std::string_view knob_name);

/// The chip's formats: model/formats/formats.def as written, whatever set this program was compiled with
/// (in a build of another set, model::kFormats holds that set instead).
std::vector<model::FormatInfo> chip_formats();

/// The chip's knobs: model/formats/formats.def as written, whatever set this program was compiled with.
std::vector<model::KnobInfo> chip_knobs();

/// Reads the overrides of a `[formats]` table: one sub-table per format, keys w, i, quant, ovf, and one
/// integer key per knob (knob_key: isqrt_newton_steps = 2). Unknown formats or keys, widths outside 1..64,
/// WRAP (the datapath never wraps) and a knob outside its [lo, hi] are ScenarioError naming the file, line
/// and key.
SetOverrides read_format_overrides(golden::TomlReader formats);

/// The chip's knobs (chip_knobs) with the overrides applied. Throws ScenarioError naming file when an
/// override names no knob or leaves its range.
std::vector<model::KnobInfo> knobs_with_overrides(const std::vector<KnobOverride>& overrides, const std::string& file);

/// The chip's formats (chip_formats) with the overrides applied. Throws ScenarioError when the set breaks a format
/// rule, naming the rule's sides, their fraction bits and the datapath step that needs it.
std::vector<model::FormatInfo> formats_with_overrides(const std::vector<FormatOverride>& overrides,
                                                      const std::string& file);

/// A formats-set file: base_def (the text of formats.def) with every WF_FORMAT line's width, integer
/// bits and modes taken from set and every WF_KNOB line's value from knobs (same names, same order);
/// comments and descriptions kept.
std::string formats_def_text(std::string_view base_def, const std::vector<model::FormatInfo>& set,
                             const std::vector<model::KnobInfo>& knobs);

}  // namespace wf::host
