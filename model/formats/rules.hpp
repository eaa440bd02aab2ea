#pragma once
// The relations between formats that the datapath's arithmetic relies on (docs/model.md, "Format rules"):
// where two values are added without a shift, one is shifted by a fixed amount, or a product is cut to a
// narrower LSB. They are written down once, here; the build checks the compiled set against them
// (static_assert below) and a word-length sweep checks every alternative set before it builds it.
#include "model/formats/formats.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace wf::model {

/// How the two sides of a format rule compare.
enum class RuleRelation : std::uint8_t {
  kEqual,    ///< same LSB: the datapath adds or moves the raw words without a shift
  kAtLeast,  ///< left side has at least the right side's fraction bits: the datapath shifts left by the difference
};

/// One rule: sum of the left formats' fraction bits RELATION sum of the right formats' (unused names: "").
struct FormatRule {
  std::array<std::string_view, 2> left;   ///< formats whose F add up to the left side
  RuleRelation relation;                  ///< how the sides must compare
  std::array<std::string_view, 2> right;  ///< formats whose F add up to the right side
  const char* why;                        ///< which step of the datapath needs it
};

/// Every format rule of the datapath (the model's blocks and the RTL assume each one).
inline constexpr FormatRule kFormatRules[] = {
    {{"ImuRaw", ""}, RuleRelation::kEqual, {"", ""}, "raw IMU codes are integers (calibration, eq 3.3)"},
    {{"ImuCal", ""}, RuleRelation::kEqual, {"ImuOffset", ""}, "calibration subtracts the offset exactly: raw - offset"},
    {{"MagScale", ""}, RuleRelation::kAtLeast, {"MagOffset", ""}, "S*raw + b aligns b to the product's LSB by a left shift"},
    {{"Quat", ""}, RuleRelation::kEqual, {"Unit", ""}, "the AHRS adds quaternion and unit-vector products unshifted"},
    {{"GainDt", ""}, RuleRelation::kEqual, {"Unit", ""}, "the AHRS scales the feedback by gain*dt on the Unit LSB"},
    {{"Threshold", ""}, RuleRelation::kEqual, {"Unit", ""}, "rejection compares |feedback|^2 with the threshold unshifted"},
    {{"Unit", "Unit"}, RuleRelation::kAtLeast, {"ImuCal", "GyroScale"},
     "the gyro half angle joins the AHRS's Unit*Unit products by a left shift"},
    {{"Pos", ""}, RuleRelation::kAtLeast, {"FixPos", ""}, "a host fix enters the fusion as an exact left shift"},
    {{"Dmx", ""}, RuleRelation::kAtLeast, {"Dist", ""}, "|D_mx| is added to the distance (Dmx has the finer LSB)"},
    {{"Heading", ""}, RuleRelation::kEqual, {"Unit", ""}, "the fusion takes the heading as a Unit direction (D = D_mx * h)"},
};

/// How a width rule bounds its formats' total bits.
enum class WidthRelation : std::uint8_t {
  kWidestAtLeast,  ///< the widest of the formats has at least `bits` bits
  kEachAtMost,     ///< every one of the formats has at most `bits` bits
  kSameAsFirst,    ///< every one of the formats has the first one's width (`bits` unused)
};

/// One rule on total widths (W) that the RTL's fixed word sizes rely on (unused names: "").
struct WidthRule {
  std::array<std::string_view, 4> formats;  ///< the formats it bounds
  WidthRelation relation;                   ///< how
  int bits;                                 ///< the bound
  const char* why;                          ///< which RTL word needs it
};

/// Every width rule of the RTL (rtl/wf_ahrs.sv, rtl/wf_fusion.sv).
inline constexpr WidthRule kWidthRules[] = {
    {{"Unit", "CrossGM", "HalfAngle", "Quat"}, WidthRelation::kWidestAtLeast, 32,
     "the AHRS operand registers are as wide as the widest of these and its normalization reads 32 bits of one"},
    {{"ImuCal", "CrossGM", "Unit", "Quat"}, WidthRelation::kEachAtMost, 32,
     "the AHRS normalization takes its vectors (acceleration, GM, C, q) as 32-bit words"},
    {{"Heading", "Unit", "", ""}, WidthRelation::kSameAsFirst, 0,
     "the fusion reads the heading words as Unit words"},
};

/// Total bits of the format named name in formats (nothing when no format has that name).
constexpr std::optional<int> width_of(std::span<const FormatInfo> formats, std::string_view name) {
  for (const FormatInfo& f : formats) {
    if (name == f.name) return f.w;
  }
  return std::nullopt;
}

/// True when the formats satisfy the width rule (false also when a name is missing).
constexpr bool width_rule_holds(std::span<const FormatInfo> formats, const WidthRule& rule) {
  int widest = 0;
  std::optional<int> first;
  for (const std::string_view n : rule.formats) {
    if (n.empty()) continue;
    const std::optional<int> w = width_of(formats, n);
    if (!w) return false;
    if (!first) first = *w;
    widest = *w > widest ? *w : widest;
    if (rule.relation == WidthRelation::kEachAtMost && *w > rule.bits) return false;
    if (rule.relation == WidthRelation::kSameAsFirst && *w != *first) return false;
  }
  return rule.relation != WidthRelation::kWidestAtLeast || widest >= rule.bits;
}

/// Index of the first width rule the formats break, or -1 when all hold.
constexpr int first_broken_width_rule(std::span<const FormatInfo> formats) {
  for (std::size_t k = 0; k < std::size(kWidthRules); ++k) {
    if (!width_rule_holds(formats, kWidthRules[k])) return static_cast<int>(k);
  }
  return -1;
}

/// Fraction bits of the format named name in formats (0 for "", the unused slot of a side; nothing when no
/// format has that name).
constexpr std::optional<int> fraction_bits_of(std::span<const FormatInfo> formats, std::string_view name) {
  if (name.empty()) return 0;
  for (const FormatInfo& f : formats) {
    if (name == f.name) return f.f();
  }
  return std::nullopt;
}

/// Sum of the fraction bits of one side of a rule (nothing when a name is missing from formats).
constexpr std::optional<int> side_fraction_bits(std::span<const FormatInfo> formats,
                                                const std::array<std::string_view, 2>& side) {
  const std::optional<int> first = fraction_bits_of(formats, side[0]);
  const std::optional<int> second = fraction_bits_of(formats, side[1]);
  if (!first || !second) return std::nullopt;
  return *first + *second;
}

/// True when the formats satisfy the rule (false also when a name is missing).
constexpr bool rule_holds(std::span<const FormatInfo> formats, const FormatRule& rule) {
  const std::optional<int> left = side_fraction_bits(formats, rule.left);
  const std::optional<int> right = side_fraction_bits(formats, rule.right);
  if (!left || !right) return false;
  return rule.relation == RuleRelation::kEqual ? *left == *right : *left >= *right;
}

/// Index of the first rule the formats break, or -1 when all hold.
constexpr int first_broken_rule(std::span<const FormatInfo> formats) {
  for (std::size_t k = 0; k < std::size(kFormatRules); ++k) {
    if (!rule_holds(formats, kFormatRules[k])) return static_cast<int>(k);
  }
  return -1;
}

// The compiled formats (formats.def, or the set a sweep point names) must satisfy every rule; a sweep checks
// a set before building it and says which rule breaks (model/formats/rules.hpp).
static_assert(first_broken_width_rule(kFormats) == -1,
              "the formats break a width rule of kWidthRules (model/formats/rules.hpp): check the set with "
              "model::first_broken_width_rule");
static_assert(first_broken_rule(kFormats) == -1,
              "the formats break a rule of kFormatRules (model/formats/rules.hpp): check the set with "
              "model::first_broken_rule");

}  // namespace wf::model
