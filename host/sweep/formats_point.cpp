#include "host/sweep/formats_point.hpp"

#include "model/formats/rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <iterator>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace wf::host {

namespace {

// Limits of a sweep point's format (fx holds at most 64-bit words; integer bits may exceed the width or be
// negative, as in sc_fixed, within these bounds).
constexpr int kMinWidth = 1;
constexpr int kMaxWidth = 64;
constexpr int kMinIntegerBits = -64;
constexpr int kMaxIntegerBits = 128;

/// The names of a rule side, joined: "Unit+Unit", "ImuRaw" (an empty side is "0").
std::string side_text(const std::array<std::string_view, 2>& side, std::span<const model::FormatInfo> set) {
  std::string names, bits;
  for (const std::string_view n : side) {
    if (n.empty()) continue;
    names += (names.empty() ? "" : "+") + std::string(n) + ".F";
    bits += (bits.empty() ? "" : "+") + std::to_string(model::fraction_bits_of(set, n).value());
  }
  return names.empty() ? std::string("0") : fmt::format("{} ({})", names, bits);
}

}  // namespace

std::vector<model::FormatInfo> chip_formats() {
  return {
#define WF_FORMAT(N, W, I, S, Q, O, U, D) model::FormatInfo{#N, W, I, S != 0, model::Quant::Q, model::Ovf::O, U, D},
#include "model/formats/formats.def"
#undef WF_FORMAT
  };
}

std::string knob_key(std::string_view knob_name) {
  std::string key;
  for (std::size_t k = 0; k < knob_name.size(); ++k) {
    const auto c = static_cast<unsigned char>(knob_name[k]);
    if (std::isupper(c) && k != 0) key += '_';
    key += static_cast<char>(std::tolower(c));
  }
  return key;
}

std::vector<model::KnobInfo> chip_knobs() {
  return {
#define WF_KNOB(N, V, LO, HI, D) model::KnobInfo{#N, V, LO, HI, D},
#include "model/formats/formats.def"
#undef WF_KNOB
  };
}

SetOverrides read_format_overrides(golden::TomlReader formats) {
  SetOverrides all;
  for (const model::KnobInfo& k : chip_knobs()) {
    const std::string key = knob_key(k.name);
    if (formats.has(key)) all.knobs.push_back({k.name, static_cast<int>(formats.integer(key, k.value, k.lo, k.hi))});
  }
  std::vector<FormatOverride>& out = all.formats;
  for (const model::FormatInfo& base : chip_formats()) {
    if (!formats.has(base.name)) continue;
    golden::TomlReader t = formats.table(base.name);
    FormatOverride o{base.name, {}, {}, {}, {}};
    if (t.has("w")) o.w = static_cast<int>(t.integer("w", base.w, kMinWidth, kMaxWidth));
    if (t.has("i")) o.i = static_cast<int>(t.integer("i", base.i, kMinIntegerBits, kMaxIntegerBits));
    if (t.has("quant")) {
      const std::string q = t.string("quant", "");
      o.quant = fx::parse_quant(q);
      if (!o.quant) t.fail("quant", fmt::format("'{}' is not a quantization mode (docs/fx.md)", q));
    }
    if (t.has("ovf")) {
      const std::string v = t.string("ovf", "");
      o.ovf = fx::parse_ovf(v);
      if (!o.ovf) t.fail("ovf", fmt::format("'{}' is not an overflow mode (docs/fx.md)", v));
      if (*o.ovf == model::Ovf::WRAP) t.fail("ovf", "WRAP: the datapath never wraps (docs/model.md)");
    }
    t.finish();
    out.push_back(o);
  }
  formats.finish();  // a table naming no format or knob of formats.def is refused here, at its line
  return all;
}

std::vector<model::KnobInfo> knobs_with_overrides(const std::vector<KnobOverride>& overrides, const std::string& file) {
  std::vector<model::KnobInfo> knobs = chip_knobs();
  for (const KnobOverride& o : overrides) {
    const auto k = std::find_if(knobs.begin(), knobs.end(), [&](const model::KnobInfo& x) { return o.name == x.name; });
    if (k == knobs.end()) throw golden::ScenarioError(fmt::format("{}: no knob named '{}'", file, o.name));
    if (o.value < k->lo || o.value > k->hi) {
      throw golden::ScenarioError(
          fmt::format("{}: {} = {} is outside {} .. {} ({})", file, knob_key(k->name), o.value, k->lo, k->hi, k->what));
    }
    k->value = o.value;
  }
  return knobs;
}

std::vector<model::FormatInfo> formats_with_overrides(const std::vector<FormatOverride>& overrides,
                                                      const std::string& file) {
  std::vector<model::FormatInfo> set = chip_formats();
  for (const FormatOverride& o : overrides) {
    bool found = false;
    for (model::FormatInfo& f : set) {
      if (o.name != f.name) continue;
      found = true;
      f.w = o.w.value_or(f.w);
      f.i = o.i.value_or(f.i);
      f.quant = o.quant.value_or(f.quant);
      f.ovf = o.ovf.value_or(f.ovf);
    }
    if (!found) throw golden::ScenarioError(fmt::format("{}: no format named '{}'", file, o.name));
  }
  const int broken_width = model::first_broken_width_rule(set);
  if (broken_width >= 0) {
    const model::WidthRule& r = model::kWidthRules[broken_width];
    std::string widths;
    for (const std::string_view n : r.formats) {
      if (!n.empty()) widths += fmt::format("{}{}.W = {}", widths.empty() ? "" : ", ", n, model::width_of(set, n).value());
    }
    const char* relation = r.relation == model::WidthRelation::kWidestAtLeast ? "the widest must have at least"
                           : r.relation == model::WidthRelation::kEachAtMost  ? "each must have at most"
                                                                              : "all must have the same width";
    const std::string bound = r.relation == model::WidthRelation::kSameAsFirst ? "" : fmt::format(" {} bits", r.bits);
    throw golden::ScenarioError(fmt::format("{}: the formats break a width rule of the RTL: {}: {}{}: {} "
                                            "(model/formats/rules.hpp)",
                                            file, widths, relation, bound, r.why));
  }
  const int broken = model::first_broken_rule(set);
  if (broken >= 0) {
    const model::FormatRule& r = model::kFormatRules[broken];
    const char* relation = r.relation == model::RuleRelation::kEqual ? "must equal" : "must be at least";
    throw golden::ScenarioError(fmt::format("{}: the formats break a rule of the datapath: {} {} {}: {} "
                                            "(model/formats/rules.hpp)",
                                            file, side_text(r.left, set), relation, side_text(r.right, set), r.why));
  }
  return set;
}

std::string formats_def_text(std::string_view base_def, const std::vector<model::FormatInfo>& set,
                             const std::vector<model::KnobInfo>& knobs) {
  // WF_FORMAT(Name, W, I, Signed, Quant, Ovf, ...): the fields a point may change keep their column.
  static const std::regex kLine(R"(^WF_FORMAT\((\s*)(\w+),(\s*)(-?\d+),(\s*)(-?\d+),(\s*[01],)(\s*)(\w+),(\s*)(\w+),(.*)$)");
  // WF_KNOB(Name, Value, Lo, Hi, what): the value keeps its column.
  static const std::regex kKnobLine(R"(^WF_KNOB\((\w+),(\s*)(-?\d+),(.*)$)");
  std::istringstream in{std::string(base_def)};
  std::ostringstream out;
  std::size_t next = 0;
  std::size_t next_knob = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, kKnobLine)) {
      if (next_knob >= knobs.size() || m[1].str() != knobs[next_knob].name) {
        throw std::invalid_argument(fmt::format("formats set: knob {} of formats.def is '{}', the set has '{}'", next_knob,
                                                m[1].str(), next_knob < knobs.size() ? knobs[next_knob].name : "(none)"));
      }
      const std::string value = std::to_string(knobs[next_knob++].value);
      const int width = static_cast<int>(m[2].length() + m[3].length());
      out << "WF_KNOB(" << m[1].str() << ',' << fmt::format("{:>{}}", value, std::max(width, static_cast<int>(value.size()) + 1))
          << ',' << m[4].str() << '\n';
      continue;
    }
    if (!std::regex_match(line, m, kLine)) {
      out << line << '\n';
      continue;
    }
    if (next >= set.size() || m[2].str() != set[next].name) {
      throw std::invalid_argument(fmt::format("formats set: format {} of formats.def is '{}', the set has '{}'",
                                              next, m[2].str(), next < set.size() ? set[next].name : "(none)"));
    }
    const model::FormatInfo& f = set[next++];
    // Right-aligned in the original field (spaces after the comma plus the number), wider if it must be.
    const auto field = [&](int spaces, int digits, const std::string& value) {
      const int width = spaces + digits;
      return fmt::format("{:>{}}", value, std::max(width, static_cast<int>(value.size()) + 1));
    };
    out << "WF_FORMAT(" << m[1].str() << m[2].str() << ','
        << field(static_cast<int>(m[3].length()), static_cast<int>(m[4].length()), std::to_string(f.w)) << ','
        << field(static_cast<int>(m[5].length()), static_cast<int>(m[6].length()), std::to_string(f.i)) << ','
        << m[7].str() << m[8].str() << fx::name(f.quant) << ',' << m[10].str() << fx::name(f.ovf) << ','
        << m[12].str() << '\n';
  }
  if (next != set.size()) {
    throw std::invalid_argument(fmt::format("formats set: formats.def has {} formats, the set {}", next, set.size()));
  }
  if (next_knob != knobs.size()) {
    throw std::invalid_argument(fmt::format("formats set: formats.def has {} knobs, the set {}", next_knob, knobs.size()));
  }
  return out.str();
}

}  // namespace wf::host
