// Flow accumulation, calibration, heading and fusion: behaviour, corner cases and saturation flags.
#include "model/datapath/calib.hpp"
#include "model/datapath/datapath.hpp"
#include "model/datapath/flow_accum.hpp"
#include "model/datapath/fusion.hpp"
#include "model/datapath/heading.hpp"
#include "model/formats/cast.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <random>
#include <utility>

namespace wf::model {
namespace {

double real(std::int64_t raw, const FormatInfo& f) { return to_real(raw, f); }

/// Independent reference of RND (half up) on a right shift by s > 0: floor((v + 2^(s-1)) / 2^s).
i128 half_up(i128 v, int s) { return (v + (i128{1} << (s - 1))) >> s; }

std::array<CameraIn, kCameras> cams(std::int64_t dx, std::int64_t squal = 100) {
  std::array<CameraIn, kCameras> c{};
  for (auto& x : c) x = {dx, 0, squal};
  return c;
}

TEST(ModelFlow, MeanOfInContactCamerasTimesCoefficient) {
  RegisterFile rf;
  const FlowSettings s = FlowSettings::from(rf);
  FlowAccum f;
  std::uint32_t st = 0;
  auto c = cams(0);
  c[0] = {10, 0, 50};
  c[1] = {20, 0, 50};
  c[2] = {-3, 0, 0};   // no contact: ignored
  c[3] = {33, 0, 9};
  const FlowOut o = f.step(c, s, st);
  EXPECT_EQ(o.n_contact, 3);
  EXPECT_NEAR(real(o.d_mx, fmts::Dmx::info), 21.0 * 3.5e-5, 1e-10);
  EXPECT_EQ(st, 0u);
  EXPECT_EQ(f.step(cams(5, 0), s, st).d_mx, 0);  // nobody in contact
}

TEST(ModelFlow, CameraMaskAndQualityThreshold) {
  RegisterFile rf;
  rf.write(Reg::CamMask, 0b0010);
  rf.write(Reg::SqualMin, 60);
  const FlowSettings s = FlowSettings::from(rf);
  FlowAccum f;
  std::uint32_t st = 0;
  auto c = cams(7, 60);
  c[1] = {-4, 0, 60};
  EXPECT_NEAR(real(f.step(c, s, st).d_mx, fmts::Dmx::info), -4 * 3.5e-5, 1e-10);
  c[1].squal = 59;
  EXPECT_EQ(f.step(c, s, st).d_mx, 0);
}

TEST(ModelFlow, AnExamsDistanceAtFullScaleCountsDoesNotOverflow) {
  // A real exam travels less than 20 m (docs/model.md, "Formats": Dist): 20 m of +-127 counts on every
  // camera (4.4 mm per sample, the fastest the cameras report) fits Dist with no flag.
  constexpr double kExamDistanceM = 20.0;
  RegisterFile rf;
  const FlowSettings s = FlowSettings::from(rf);
  FlowAccum f;
  std::uint32_t st = 0;
  FlowOut o;
  const int n = static_cast<int>(kExamDistanceM / (127 * 3.5e-5));
  for (int k = 0; k < n; ++k) o = f.step(cams(k % 2 ? 127 : -127), s, st);
  EXPECT_EQ(st, 0u);
  EXPECT_NEAR(real(o.dist, fmts::Dist::info), n * 127 * 3.5e-5, 1e-3);
}

TEST(ModelFlow, DmxClipsAndFlagsOnlyWhenTheStepIsTooLarge) {
  RegisterFile rf;
  rf.write(Reg::DxCoefR, fmts::DxCoef::info.max_raw());  // 1.95 mm per count: 127 counts exceed Dmx
  const FlowSettings s = FlowSettings::from(rf);
  FlowAccum f;
  std::uint32_t st = 0;
  EXPECT_NE(f.step(cams(15), s, st).d_mx, fmts::Dmx::info.max_raw());
  EXPECT_EQ(st, 0u);  // 15 * 1.95 mm = 29.3 mm < 31.25 mm
  EXPECT_EQ(f.step(cams(17), s, st).d_mx, fmts::Dmx::info.max_raw());
  EXPECT_EQ(st, sticky::SatFlow);
}

TEST(ModelFlow, DistanceSaturatesAndFlagsExactlyWhenFull) {
  RegisterFile rf;
  rf.write_real(Reg::DxCoefR, 2.4e-4);  // 30.7 mm per sample at -128 counts: fits Dmx
  const FlowSettings s = FlowSettings::from(rf);
  FlowAccum f;
  std::uint32_t st = 0;
  std::int64_t prev = 0;
  for (int k = 0; k < 400000; ++k) {
    const FlowOut o = f.step(cams(-128), s, st);
    constexpr int shift = fmts::Dmx::F - fmts::Dist::F;  // |D_mx| is added on Dmx's finer LSB
    const i128 exact = half_up(i128{prev} * (i128{1} << shift) - o.d_mx, shift);
    const bool clips = exact > fmts::Dist::info.max_raw();
    ASSERT_EQ(st != 0, clips) << k;
    if (clips) {
      EXPECT_EQ(o.dist, fmts::Dist::info.max_raw());
      // after the samples that fill Dist's range at 30.7 mm each, not before
      EXPECT_NEAR(k, real(fmts::Dist::info.max_raw(), fmts::Dist::info) / (128 * 2.4e-4), 2.0);
      return;
    }
    prev = o.dist;
  }
  FAIL() << "never saturated";
}

TEST(ModelCalib, MagnetometerFlagSetExactlyWhenClipping) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::int64_t> raw(-32768, 32767);
  std::uniform_real_distribution<double> sd(-3.9, 3.9);
  for (int k = 0; k < 20000; ++k) {
    RegisterFile rf;
    for (int j = 0; j < 9; ++j) rf.write_real(static_cast<Reg>(static_cast<int>(Reg::MagS00) + j), sd(rng));
    const CalibSettings s = CalibSettings::from(rf);
    const std::array<std::int64_t, 3> m = {raw(rng), raw(rng), raw(rng)};
    std::uint32_t st = 0;
    const CalibOut o = CalibBlock::step({0, 0, 0}, {0, 0, 0}, m, s, st);
    bool clip = false;
    for (int i = 0; i < 3; ++i) {
      i128 sum = 0;
      for (int j = 0; j < 3; ++j) sum += i128{s.mag_s[3 * i + j]} * m[j];
      const i128 r = half_up(sum, fmts::MagScale::F - fmts::MagCal::F);
      if (!fits(r, fmts::MagCal::info)) clip = true;
      else ASSERT_EQ(o.mag[i], static_cast<std::int64_t>(r));
    }
    ASSERT_EQ(st != 0, clip);
  }
}

TEST(ModelCalib, OffsetsAreExact) {
  RegisterFile rf;
  rf.write_real(Reg::GyroOffX, 12.25);
  rf.write_real(Reg::AccOffZ, -32768.0);
  std::uint32_t st = 0;
  const CalibOut o = CalibBlock::step({0, 0, 32767}, {-32768, 0, 0}, {0, 0, 0}, CalibSettings::from(rf), st);
  EXPECT_DOUBLE_EQ(real(o.gyro[0], fmts::ImuCal::info), -32780.25);
  EXPECT_DOUBLE_EQ(real(o.acc[2], fmts::ImuCal::info), 65535.0);
  EXPECT_EQ(st, 0u);
}

TEST(ModelHeading, EqualsRotationMatrixColumn) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0, 1);
  for (int k = 0; k < 20000; ++k) {
    double q[4] = {n(rng), n(rng), n(rng), n(rng)};
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    std::array<std::int64_t, 4> qr{};
    for (int i = 0; i < 4; ++i) qr[i] = std::llround(std::ldexp(q[i] / len, fmts::Quat::F));
    const double one = std::ldexp(1.0, fmts::Quat::F);
    const double w = qr[0] / one, x = qr[1] / one, y = qr[2] / one, z = qr[3] / one;
    // The homogeneous form (eq 3.4 with |q|^2 in place of 1), exact in double for the quantized q: what is
    // left is the heading's own rounding, half an LSB.
    const double r[3][3] = {{w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
                            {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
                            {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}};
    for (int axis = 0; axis < 3; ++axis) {
      const auto h = HeadingBlock::step(qr, axis);
      const double tol = 0.5 * std::ldexp(1.0, -fmts::Heading::F) + 1e-15;
      for (int i = 0; i < 3; ++i) ASSERT_NEAR(real(h[i], fmts::Heading::info), r[i][axis], tol);
    }
  }
}

// A q off the unit sphere never reaches the block on the chip (the AHRS normalizes it every sample, so
// the block has no status bit); handed one directly, the block still saturates instead of wrapping.
TEST(ModelHeading, OffUnitQuaternionSaturates) {
  const std::int64_t m = fmts::Quat::info.max_raw();  // |q| ~ 2.8: far from unit
  const auto h = HeadingBlock::step({m, m, 0, 0}, 2);
  EXPECT_EQ(h[1], fmts::Heading::info.min_raw());
  EXPECT_EQ(h[2], 0);
}

/// A fusion block under the settings of a register file (start() applies the test's writes and resets
/// the block), with the sticky status its steps collect.
class ModelFusion : public ::testing::Test {
 protected:
  void start(std::initializer_list<std::pair<Reg, std::int64_t>> writes = {}) {
    for (const auto& [r, raw] : writes) rf.write(r, raw);
    s = FusionSettings::from(rf);
    f.reset(s);
  }
  FusionOut step(std::int64_t d_mx, const std::array<std::int64_t, 3>& heading, const ChipInput& in) {
    return f.step(d_mx, heading, in, s, st);
  }
  RegisterFile rf;
  FusionSettings s;
  FusionBlock f;
  std::uint32_t st = 0;
};

TEST_F(ModelFusion, PureOdometryWithoutFix) {
  start();
  ChipInput in;
  const std::int64_t d = std::int64_t{1} << 30;  // 2^-6 m
  const std::array<std::int64_t, 3> h = {0, std::int64_t{1} << fmts::Heading::F, 0};
  FusionOut o;
  for (int k = 0; k < 10; ++k) o = step(d, h, in);
  EXPECT_DOUBLE_EQ(real(o.pos[1], fmts::Pos::info), 10.0 / 64);
  EXPECT_EQ(o.pos[0], 0);
  EXPECT_FALSE(o.fix_used);
  EXPECT_EQ(st, 0u);
}

TEST_F(ModelFusion, AlphaRampAndComplementaryUpdate) {
  start({{Reg::FuseEnable, 1}, {Reg::DirSource, 1}});
  ChipInput in;
  in.fix_valid = 1;
  in.fix_moment = {0, 0, 1 << 30};
  in.fix_pos = {1 << 26, 0, 0};  // 0.125 m
  FusionOut o = step(0, {}, in);  // first fix: taken as the position
  EXPECT_DOUBLE_EQ(real(o.pos[0], fmts::Pos::info), 0.125);
  EXPECT_TRUE(o.fix_used && o.have_direction);
  // 35 counts of 0.035 mm along +z: alpha halfway between min and max
  bool clip = false;
  const std::int64_t d = to_raw(35 * 3.5e-5, fmts::Dmx::info, clip);
  in.fix_pos = {0, 0, 0};
  o = step(d, {}, in);
  const double a = 0.01 + 0.09 * 0.5;
  EXPECT_NEAR(real(o.alpha, fmts::Alpha::info), a, 1e-7);
  EXPECT_NEAR(real(o.pos[0], fmts::Pos::info), (1 - a) * 0.125, 1e-8);
  EXPECT_NEAR(real(o.pos[2], fmts::Pos::info), (1 - a) * 35 * 3.5e-5, 1e-8);
  // large displacement: alpha capped at alpha_max
  o = step(d * 10, {}, in);
  EXPECT_EQ(o.alpha, s.alpha_max);
  EXPECT_EQ(st, 0u);
}

TEST_F(ModelFusion, InnovationClipsAndFlagsOnlyThen) {
  start({{Reg::FuseEnable, 1}});
  ChipInput fix;
  fix.fix_valid = 1;
  fix.fix_moment = {1 << 30, 0, 0};
  step(0, {}, fix);  // first fix at the origin
  const ChipInput none;
  const std::array<std::int64_t, 3> hx = {std::int64_t{1} << fmts::Heading::F, 0, 0};
  FusionOut o;
  for (int k = 0; k < 300; ++k) o = step(fmts::Dmx::info.max_raw(), hx, none);  // 9.4 m of odometry
  EXPECT_EQ(st, 0u);
  EXPECT_GT(real(o.pos[0], fmts::Pos::info), 9.0);
  fix.fix_pos = {-(std::int64_t{1} << 31), 0, 0};  // -4 m: innovation -13.4 m exceeds Innov (+-8 m)
  o = step(0, hx, fix);
  EXPECT_EQ(st, sticky::SatFusion);
}

TEST_F(ModelFusion, ZeroMomentKeepsTheDirectionAndFlags) {
  start({{Reg::DirSource, 1}});
  ChipInput in;
  in.fix_valid = 1;  // zero moment
  const FusionOut o = step(1 << 20, {}, in);
  EXPECT_EQ(st, sticky::ZeroNorm);
  EXPECT_FALSE(o.have_direction);
  EXPECT_EQ(o.pos, (std::array<std::int64_t, 3>{}));
}

TEST(ModelDatapath, OutOfRangeRegisterWriteSetsStickyRegClampUntilCleared) {
  Datapath dp;
  dp.write_reg(Reg::AlphaMax, RegisterFile::hi_raw(Reg::AlphaMax) + 1);
  ChipInput in;
  EXPECT_EQ(dp.step(in).status & sticky::RegClamp, sticky::RegClamp);
  EXPECT_EQ(dp.step(in).status & sticky::RegClamp, sticky::RegClamp);  // sticky
  dp.clear_status();
  EXPECT_EQ(dp.step(in).status & sticky::RegClamp, 0u);
}

}  // namespace
}  // namespace wf::model
