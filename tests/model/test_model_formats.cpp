// Formats: cast semantics (rounding, saturation flag exactly on clipping), register clamping, and the
// generated SystemVerilog package being current.
#include "model/datapath/registers.hpp"
#include "model/formats/cast.hpp"
#include "model/formats/sv_package.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

namespace wf::model {
namespace {

TEST(ModelFormats, ShiftRoundModes) {
  // -2.5, -1.5, 1.5, 2.5 in F1 shifted to integers
  EXPECT_EQ(shift_round(-5, 1, Quant::TRN), -3);
  EXPECT_EQ(shift_round(-5, 1, Quant::RND), -2);
  EXPECT_EQ(shift_round(-5, 1, Quant::RND_CONV), -2);
  EXPECT_EQ(shift_round(-3, 1, Quant::RND_CONV), -2);
  EXPECT_EQ(shift_round(3, 1, Quant::RND), 2);
  EXPECT_EQ(shift_round(5, 1, Quant::RND_CONV), 2);
  EXPECT_EQ(shift_round(7, 2, Quant::RND), 2);   // 1.75
  EXPECT_EQ(shift_round(-7, 2, Quant::RND), -2);
  EXPECT_EQ(shift_round(3, -2, Quant::RND), 12);  // widening is exact
}

TEST(ModelFormats, SaturationFlagExactlyWhenClipping) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int64_t> d(-(std::int64_t{1} << 40), std::int64_t{1} << 40);
  for (int k = 0; k < 200000; ++k) {
    const i128 v = d(rng);  // F38 value, cast to Unit (F30, +-2)
    std::uint32_t st = 0;
    const std::int64_t r = cast<fmts::Unit, 38>(v, st, 1u);
    const i128 rounded = shift_round(v, 8, Quant::RND);
    const bool clips = !fits(rounded, fmts::Unit::info);
    ASSERT_EQ(st != 0, clips) << static_cast<long long>(v);
    if (!clips) ASSERT_EQ(r, static_cast<std::int64_t>(rounded));
    else ASSERT_EQ(r, rounded > 0 ? fmts::Unit::info.max_raw() : fmts::Unit::info.min_raw());
  }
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

}  // namespace
}  // namespace wf::model
