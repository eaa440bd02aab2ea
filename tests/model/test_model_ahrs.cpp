// AHRS: convergence, gyro integration against float, start-up ramp, corner cases (zero accel, zero mag,
// full-scale gyro) and the quaternion norm bound.
#include "model/datapath/ahrs.hpp"
#include "model/datapath/datapath.hpp"
#include "model/datapath/normalize.hpp"
#include "model/formats/cast.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace wf::model {
namespace {

using V3 = std::array<std::int64_t, 3>;
/// Documented bound on | |q|^2 - 1 | after every normalization (docs/model.md): twice the normalization's
/// magnitude bound plus the Quat roundings (4.2e-8 with 3 Newton steps and Unit F 30; the set's own here).
constexpr double kQuatNormBound = 2 * kNormalizeMagnitudeBound + 2.0e-9 * kUnitLsbScale;

double norm2(const std::array<std::int64_t, 4>& q) {
  double s = 0;
  for (const auto c : q) s += std::ldexp(double(c), -fmts::Quat::F) * std::ldexp(double(c), -fmts::Quat::F);
  return s;
}

V3 cal(double x, double y, double z, int frac) {
  return {std::llround(std::ldexp(x, frac)), std::llround(std::ldexp(y, frac)), std::llround(std::ldexp(z, frac))};
}

struct Rig {
  RegisterFile rf;
  AhrsSettings s = AhrsSettings::from(rf);
  AhrsBlock a;
  std::uint32_t st = 0;
  Rig() { a.reset(s); }
  void step(const V3& g, const V3& acc, const V3& mag) { a.step(g, acc, mag, s, st); }
};

TEST(ModelAhrs, LevelAndNorthStaysIdentity) {
  Rig r;
  for (int k = 0; k < 500; ++k) r.step({0, 0, 0}, cal(0, 0, 16384, 8), cal(200, 0, -300, 14));
  EXPECT_NEAR(std::ldexp(double(r.a.quat()[0]), -fmts::Quat::F), 1.0, kNormalizeMagnitudeBound);
  EXPECT_EQ(r.st, 0u);
  EXPECT_EQ(r.a.flags() & (live::AccIgnored | live::MagIgnored | live::Initialising), 0u);
}

TEST(ModelAhrs, ConvergesFromATiltedStart) {
  Rig r;
  // gravity along sensor +y (capsule rolled 90 deg), north along sensor x
  for (int k = 0; k < 1500; ++k) r.step({0, 0, 0}, cal(0, 16384, 0, 8), cal(300, 0, 0, 14));
  // half gravity of q must equal (0, 0.5, 0)
  const auto& q = r.a.quat();
  const double one = std::ldexp(1.0, fmts::Quat::F);
  const double w = q[0] / one, x = q[1] / one, y = q[2] / one, z = q[3] / one;
  EXPECT_NEAR(y * z + w * x, 0.5, 1e-4);
  EXPECT_NEAR(x * z - w * y, 0.0, 1e-4);
}

TEST(ModelAhrs, GyroIntegrationMatchesFloat) {
  Rig r;
  r.rf.write(Reg::Gain, 0);  // pure gyro integration
  r.s = AhrsSettings::from(r.rf);
  r.a.reset(r.s);
  const double scale = std::ldexp(double(r.s.gyro_scale[2]), -fmts::GyroScale::F);  // z: half angle per LSB
  const std::int64_t lsb = 1310;  // 10 deg/s
  for (int k = 0; k < 50; ++k) r.step(cal(0, 0, double(lsb), 8), {0, 0, 0}, {0, 0, 0});
  double fw = 1, fz = 0;  // float reference of the same recurrence (rotation about z)
  for (int k = 0; k < 50; ++k) {
    const double t = lsb * scale;
    const double nw = fw - fz * t, nz = fz + fw * t;
    const double n = std::sqrt(nw * nw + nz * nz);
    fw = nw / n;
    fz = nz / n;
  }
  EXPECT_NEAR(std::ldexp(double(r.a.quat()[3]), -fmts::Quat::F), fz, 5e-8 * kUnitLsbScale + kNormalizeMagnitudeBound);
  EXPECT_NEAR(2 * std::atan2(fz, fw) * 180 / M_PI, 10.0, 1e-3);
}

TEST(ModelAhrs, StartupRampEndsAfterTheDocumentedSamples) {
  Rig r;
  int k = 0;
  while (k < 1000) {
    r.step({0, 0, 0}, cal(0, 0, 16384, 8), cal(200, 0, -300, 14));
    ++k;
    if ((r.a.flags() & live::Initialising) == 0) break;
  }
  EXPECT_EQ(k, 150);  // (0.2 - 0.01) / 1.2667e-3
  EXPECT_EQ(r.a.ramped_gain(), r.s.gain);
}

TEST(ModelAhrs, ZeroAccelerometerAndZeroMagnetometerAreIgnored) {
  Rig r;
  r.step({0, 0, 0}, {0, 0, 0}, {0, 0, 0});
  EXPECT_EQ(r.a.flags() & (live::AccIgnored | live::MagIgnored), live::AccIgnored | live::MagIgnored);
  // q is renormalized: 1 within the normalization's bound (exactly 1 only with 3 or more Newton steps)
  EXPECT_NEAR(std::ldexp(double(r.a.quat()[0]), -fmts::Quat::F), 1.0, kNormalizeMagnitudeBound);
  EXPECT_EQ(r.st, 0u);
  // magnetometer parallel to gravity: no west direction -> ignored, ZeroNorm
  r.step({0, 0, 0}, cal(0, 0, 16384, 8), cal(0, 0, -300, 14));
  EXPECT_EQ(r.a.flags() & (live::AccIgnored | live::MagIgnored), live::MagIgnored);
  EXPECT_EQ(r.st, sticky::ZeroNorm);
}

TEST(ModelAhrs, FullScaleGyroRestartsAndFlags) {
  Rig r;
  for (int k = 0; k < 300; ++k) r.step({0, 0, 0}, cal(0, 0, 16384, 8), cal(200, 0, -300, 14));
  EXPECT_EQ(r.a.flags() & live::Initialising, 0u);
  r.step(cal(32767, -32768, 32767, 8), cal(0, 0, 16384, 8), cal(200, 0, -300, 14));
  EXPECT_EQ(r.st, sticky::GyroRestart);
  EXPECT_EQ(r.a.flags() & (live::Initialising | live::RateRecovery), live::Initialising | live::RateRecovery);
  // just below the range: no restart
  Rig q;
  q.step(cal(32095, 0, 0, 8), cal(0, 0, 16384, 8), {0, 0, 0});
  EXPECT_EQ(q.st, 0u);
}

TEST(ModelAhrs, AccelerationRejectionAndRecovery) {
  Rig r;
  for (int k = 0; k < 300; ++k) r.step({0, 0, 0}, cal(0, 0, 16384, 8), {0, 0, 0});
  // 45 deg off gravity after start-up: rejected, then forced back by the recovery trigger
  int ignored = 0, recovered = -1;
  for (int k = 0; k < 400 && recovered < 0; ++k) {
    r.step({0, 0, 0}, cal(0, 11585, 11585, 8), {0, 0, 0});
    if (r.a.flags() & live::AccIgnored) ++ignored;
    if (r.a.flags() & live::AccRecovery) recovered = k;
  }
  EXPECT_GT(ignored, 200);
  EXPECT_EQ(recovered, 250);  // trigger exceeds the timeout after RecoveryPeriod samples
}

TEST(ModelAhrs, QuaternionNormStaysWithinBoundOnRandomInputs) {
  Datapath dp;
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<std::int64_t> raw(-32768, 32767);
  double worst = 0;
  for (int k = 0; k < 200000; ++k) {
    ChipInput in;
    for (int i = 0; i < 3; ++i) {
      in.accel[i] = raw(rng);
      in.gyro[i] = raw(rng) / 16;
      in.mag[i] = raw(rng);
    }
    const ChipOutput o = dp.step(in);
    worst = std::max(worst, std::fabs(norm2(o.quat) - 1));
    double h = 0;
    for (const auto c : o.heading) h += std::ldexp(double(c), -fmts::Heading::F) * std::ldexp(double(c), -fmts::Heading::F);
    ASSERT_NEAR(h, 1.0, 2 * kQuatNormBound + 1e-8 * kUnitLsbScale);  // |h| = |q|^2 (homogeneous heading)
  }
  std::printf("worst | |q|^2 - 1 | = %.3e (bound %.1e)\n", worst, kQuatNormBound);
  EXPECT_LE(worst, kQuatNormBound);
  EXPECT_EQ(dp.step(ChipInput{}).status & sticky::SatAhrs, 0u);
}

}  // namespace
}  // namespace wf::model
