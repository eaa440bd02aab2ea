// Formats: cast semantics (rounding, saturation flag exactly on clipping), register clamping, and the
// generated SystemVerilog package being current.
#include "model/datapath/registers.hpp"
#include "model/formats/cast.hpp"
#include "model/formats/mul_width.hpp"
#include "model/formats/rules.hpp"
#include "model/formats/sv_package.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>
#include <fstream>
#include <random>
#include <sstream>

namespace wf::model {
namespace {

/// Independent reference of RND (half up) on a right shift by s > 0: floor((v + 2^(s-1)) / 2^s).
i128 half_up(i128 v, int s) { return (v + (i128{1} << (s - 1))) >> s; }

/// Unit's fraction bits: the casts below take sources relative to them, so they hold for any formats set.
constexpr int kUnitF = fmts::Unit::F;

TEST(ModelFormats, CastRoundsWithTheTargetsMode) {
  // Unit is RND: -2.5, -1.5, 1.5, 2.5 LSB (sources one fraction bit finer) round half up; widening is exact.
  std::uint32_t st = 0;
  EXPECT_EQ((cast<fmts::Unit, kUnitF + 1>(std::int64_t{-5}, st, 1u)), -2);
  EXPECT_EQ((cast<fmts::Unit, kUnitF + 1>(std::int64_t{-3}, st, 1u)), -1);
  EXPECT_EQ((cast<fmts::Unit, kUnitF + 1>(std::int64_t{3}, st, 1u)), 2);
  EXPECT_EQ((cast<fmts::Unit, kUnitF + 1>(std::int64_t{5}, st, 1u)), 3);
  EXPECT_EQ((cast<fmts::Unit, kUnitF + 2>(std::int64_t{-7}, st, 1u)), -2);  // -1.75
  EXPECT_EQ((cast<fmts::Unit, kUnitF - 2>(std::int64_t{3}, st, 1u)), 12);
  // CountSum is TRN: floor.
  EXPECT_EQ((cast<fmts::CountSum, 1>(std::int64_t{-5}, st, 1u)), -3);
  EXPECT_EQ((cast<fmts::CountSum, 1>(std::int64_t{5}, st, 1u)), 2);
  EXPECT_EQ(st, 0u);
}

TEST(ModelFormats, SaturationFlagExactlyWhenClipping) {
  std::mt19937_64 rng(7);
  const std::int64_t span = std::int64_t{1} << (kUnitF + 10);
  std::uniform_int_distribution<std::int64_t> d(-span, span);
  for (int k = 0; k < 200000; ++k) {
    const i128 v = d(rng);  // 8 fraction bits finer than Unit (+-2), cast to Unit
    std::uint32_t st = 0;
    const std::int64_t r = cast<fmts::Unit, kUnitF + 8>(v, st, 1u);
    const i128 rounded = half_up(v, 8);
    const bool clips = !fits(rounded, fmts::Unit::info);
    ASSERT_EQ(st != 0, clips) << static_cast<long long>(v);
    if (!clips) ASSERT_EQ(r, static_cast<std::int64_t>(rounded));
    else ASSERT_EQ(r, rounded > 0 ? fmts::Unit::info.max_raw() : fmts::Unit::info.min_raw());
  }
}

TEST(ModelFormats, StatusIsStickyAcrossCasts) {
  std::uint32_t st = 4u;
  EXPECT_EQ((cast<fmts::Unit, kUnitF>(std::int64_t{1} << 40, st, 1u)), fmts::Unit::info.max_raw());
  EXPECT_EQ(st, 5u);
  EXPECT_EQ((cast<fmts::Unit, kUnitF>(std::int64_t{1}, st, 2u)), 1);  // no clip: the bit stays clear
  EXPECT_EQ(st, 5u);
}

TEST(ModelFormats, ToRawRoundsToNearestAwayFromZeroAndSaturates) {
  bool clipped = false;
  EXPECT_EQ(to_raw(2.5, fmts::ImuRaw::info, clipped), 3);
  EXPECT_EQ(to_raw(-2.5, fmts::ImuRaw::info, clipped), -3);
  EXPECT_EQ(to_raw(-2.4, fmts::ImuRaw::info, clipped), -2);
  EXPECT_FALSE(clipped);
  EXPECT_EQ(to_raw(1e30, fmts::ImuRaw::info, clipped), fmts::ImuRaw::info.max_raw());
  EXPECT_TRUE(clipped);
  clipped = false;
  EXPECT_EQ(to_raw(-0.5, fmts::Squal::info, clipped), 0);  // -1 clips to the unsigned minimum
  EXPECT_TRUE(clipped);
  clipped = false;
  EXPECT_EQ(to_raw(std::nan(""), fmts::Unit::info, clipped), fmts::Unit::info.max_raw());
  EXPECT_TRUE(clipped);
}

TEST(ModelFormats, RegistersResetInsideTheirLegalRange) {
  RegisterFile rf;
  for (int k = 0; k < kRegCount; ++k) {
    const Reg r = static_cast<Reg>(k);
    EXPECT_GE(rf.get(r), RegisterFile::lo_raw(r)) << kRegs[k].name;
    EXPECT_LE(rf.get(r), RegisterFile::hi_raw(r)) << kRegs[k].name;
    EXPECT_NEAR(rf.real(r), kRegs[k].reset, std::ldexp(1.0, -kRegs[k].format->f())) << kRegs[k].name;
  }
}

TEST(ModelFormats, OutOfRangeRegisterWritesAreClampedAndReported) {
  RegisterFile rf;
  EXPECT_TRUE(rf.write_real(Reg::AlphaMax, 1.5));
  EXPECT_DOUBLE_EQ(rf.real(Reg::AlphaMax), 1.0);
  EXPECT_TRUE(rf.write_real(Reg::AlphaMin, -0.1));
  EXPECT_EQ(rf.get(Reg::AlphaMin), 0);
  EXPECT_TRUE(rf.write(Reg::HeadingAxis, 3));
  EXPECT_EQ(rf.get(Reg::HeadingAxis), 2);
  EXPECT_TRUE(rf.write(Reg::Gain, -1));
  EXPECT_EQ(rf.get(Reg::Gain), 0);
  EXPECT_TRUE(rf.write_real(Reg::DxCoefR, 1.0));  // beyond the DxCoef format: saturates
  EXPECT_EQ(rf.get(Reg::DxCoefR), fmts::DxCoef::info.max_raw());
  EXPECT_FALSE(rf.write_real(Reg::AlphaMax, 0.2));
  EXPECT_FALSE(rf.write(Reg::HeadingAxis, 2));
}

TEST(ModelFormats, GeneratedSvPackageIsCurrent) {
  std::ifstream in("rtl/wf_formats_pkg.sv");
  ASSERT_TRUE(in) << "run from the repository root; the build generates rtl/wf_formats_pkg.sv";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), sv_package_text()) << "rebuild target wf_formats_pkg and commit rtl/wf_formats_pkg.sv";
}

/// The compiled formats with one format's integer bits changed (fraction bits move the other way).
std::vector<FormatInfo> with_integer_bits(std::string_view name, int i) {
  std::vector<FormatInfo> out(std::begin(kFormats), std::end(kFormats));
  const auto it = std::find_if(out.begin(), out.end(), [&](const FormatInfo& f) { return name == f.name; });
  EXPECT_NE(it, out.end()) << name;
  if (it != out.end()) it->i = i;
  return out;
}

TEST(ModelFormatRules, TheChipsFormatsKeepEveryRule) { EXPECT_EQ(first_broken_rule(kFormats), -1); }

TEST(ModelFormatRules, EachKindOfBreakIsFound) {
  // Quat one fraction bit coarser than Unit: the AHRS could no longer add them unshifted.
  const auto quat = with_integer_bits("Quat", fmts::Quat::info.i + 1);
  const int broken = first_broken_rule(quat);
  ASSERT_GE(broken, 0);
  EXPECT_EQ(kFormatRules[broken].left[0], "Quat");
  // Pos coarser than FixPos: a host fix would need a right shift (a rounding the fusion does not have).
  const auto pos = with_integer_bits("Pos", fmts::Pos::info.w - fmts::FixPos::F + 1);
  ASSERT_GE(first_broken_rule(pos), 0);
  EXPECT_EQ(kFormatRules[first_broken_rule(pos)].left[0], "Pos");
  // A finer Pos keeps the rule (kAtLeast), a finer Dist than Dmx does not.
  EXPECT_EQ(first_broken_rule(with_integer_bits("Pos", fmts::Pos::info.i - 2)), -1);
  const auto dist = with_integer_bits("Dist", fmts::Dist::info.w - fmts::Dmx::F - 1);
  ASSERT_GE(first_broken_rule(dist), 0);
  EXPECT_EQ(kFormatRules[first_broken_rule(dist)].left[0], "Dmx");
}

TEST(ModelFormatRules, AMissingFormatBreaksTheRulesNamingIt) {
  std::vector<FormatInfo> no_unit;
  for (const FormatInfo& f : kFormats) {
    if (std::string_view(f.name) != "Unit") no_unit.push_back(f);
  }
  const int broken = first_broken_rule(no_unit);
  ASSERT_GE(broken, 0);
  const FormatRule& rule = kFormatRules[broken];
  EXPECT_FALSE(side_fraction_bits(no_unit, rule.left) && side_fraction_bits(no_unit, rule.right));
  EXPECT_FALSE(fraction_bits_of(no_unit, "Unit").has_value());
  EXPECT_EQ(fraction_bits_of(no_unit, ""), 0);
}

/// The chip's formats with format `name` at w total bits, keeping its fraction bits.
std::vector<FormatInfo> with_width(std::vector<FormatInfo> set, std::string_view name, int w) {
  for (FormatInfo& f : set) {
    if (name == f.name) {
      f.i += w - f.w;
      f.w = w;
    }
  }
  return set;
}

TEST(ModelFormatRules, WidthRulesHoldForTheChipAndNameTheirBreak) {
  const std::vector<FormatInfo> chip(std::begin(kFormats), std::end(kFormats));
  EXPECT_EQ(first_broken_width_rule(chip), -1);
  // A 40-bit quaternion: the AHRS normalization takes q as a 32-bit word.
  const int wide = first_broken_width_rule(with_width(chip, "Quat", 40));
  ASSERT_GE(wide, 0);
  EXPECT_EQ(kWidthRules[wide].relation, WidthRelation::kEachAtMost);
  // The heading narrower than Unit: the fusion reads the heading words as Unit words.
  const int head = first_broken_width_rule(with_width(chip, "Heading", 24));
  ASSERT_GE(head, 0);
  EXPECT_EQ(kWidthRules[head].relation, WidthRelation::kSameAsFirst);
}

TEST(ModelMulWidth, FollowsTheWidestOperand) {
  std::vector<FormatInfo> set(std::begin(kFormats), std::end(kFormats));
  // The chip: 33 operand bits (Unit + carry, |Dmx|, 2^HalfAngle.F) and the spare bit.
  EXPECT_EQ(widest_mul_operand(set), 33);
  EXPECT_EQ(mul_width(set, 1), 34);
  // Narrower Unit, Dmx and HalfAngle: the widest operands are the 32-bit formats (CrossGM, MagCal, ...).
  for (const char* name : {"Unit", "Quat", "Heading", "GainDt", "Threshold"}) set = with_width(set, name, 24);
  set = with_width(set, "Dmx", 28);
  for (FormatInfo& f : set) {
    if (std::string_view(f.name) == "HalfAngle") f = FormatInfo{f.name, 28, 1, true, f.quant, f.ovf, f.unit, f.what};
  }
  EXPECT_EQ(widest_mul_operand(set), 32);
  // A wider operand widens the multiplier: a 40-bit CountMean.
  EXPECT_EQ(widest_mul_operand(with_width(set, "CountMean", 40)), 40);
  // An unsigned operand needs a sign bit: IsqrtMant's 26 bits are a 27-bit signed operand.
  const MulOperand mant{"IsqrtMant", MulOperandKind::kWord, 0, ""};
  EXPECT_EQ(mul_operand_bits(set, mant), fmts::IsqrtMant::info.w + 1);
}

}  // namespace
}  // namespace wf::model
