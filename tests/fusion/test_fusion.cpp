// MagnetOFuse: dynamic alpha (docs/fusion.md), the complementary update, odometry-mag, and the whole
// Method 2 chain on synthetic dipole data with camera counts.
#include "golden/algorithms/fusion/magnetofuse.hpp"
#include "golden/algorithms/fusion/methods.hpp"
#include "golden/algorithms/magnetic/dipole.hpp"
#include "golden/algorithms/magnetic/pso.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wf::golden::fusion {
namespace {

constexpr double kDt = 0.02;
constexpr int kCountsPerSample = 10;  // 10 counts * dx_coef (0.035 mm) = 0.35 mm per 20 ms = 1.75 cm/s
const double kMPerCount = MagnetOFuseSettings{}.dx_coef_cm * units::kMPerCm;
const Vec3 kDir = Vec3(1, 0.3, 0.1).normalized();
const Vec3 kStart(0.0, 0.03, 0.06);

Vec3 truth_at(double t) {
  return kStart + kDir * (t / kDt) * kCountsPerSample * kMPerCount;
}

std::vector<BeltSample> camera_run(int n, double noise_T = 0.0) {
  const auto sensors = magnetic::thesis_sensor_positions_m();
  magnetic::SplitMix64 rng(8);
  std::vector<BeltSample> belt(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    auto& b = belt[static_cast<std::size_t>(k)];
    b.t_s = k * kDt;
    // Counts of sample k are the motion from sample k-1 to k.
    b.cameras = {CameraReport{static_cast<std::int8_t>(k == 0 ? 0 : kCountsPerSample), 0, 100}};
    for (const auto& s : sensors) {
      const Vec3 bf = magnetic::dipole_field(s, truth_at(b.t_s), kDir, magnetic::dipole_constant_Tm3(1.0));
      b.b_T.push_back(bf + Vec3(20e-6, 3e-6, -40e-6) +
                      noise_T * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5));
    }
  }
  return belt;
}

TEST(DynamicAlpha, FollowsTheDesignFormula) {
  const MagnetOFuseSettings s;  // 0.01 .. 0.1, saturating at 70 counts
  EXPECT_DOUBLE_EQ(dynamic_alpha(s, 0), 0.01);
  EXPECT_DOUBLE_EQ(dynamic_alpha(s, 35), 0.01 + 0.09 * 0.5);
  EXPECT_DOUBLE_EQ(dynamic_alpha(s, -35), 0.01 + 0.09 * 0.5);
  EXPECT_DOUBLE_EQ(dynamic_alpha(s, 70), 0.1);
  EXPECT_DOUBLE_EQ(dynamic_alpha(s, 127), 0.1);
  MagnetOFuseSettings f = s;
  f.fixed_alpha = 0.2;
  EXPECT_DOUBLE_EQ(dynamic_alpha(f, 0), 0.2);
  EXPECT_DOUBLE_EQ(dynamic_alpha(f, 100), 0.2);
  MagnetOFuseSettings eq = s;  // alpha_min == alpha_max disables the controller (thesis §6.1)
  eq.alpha_min = eq.alpha_max = 0.5;
  EXPECT_DOUBLE_EQ(dynamic_alpha(eq, 50), 0.5);
}

TEST(AxialCounts, IgnoresCamerasWithoutContact) {
  EXPECT_DOUBLE_EQ(axial_counts({{10, 0, 50}, {20, 0, 60}, {-100, 0, 0}}, 1), 15.0);
  EXPECT_DOUBLE_EQ(axial_counts({{10, 0, 0}}, 1), 0.0);
}

TEST(MagnetOFuse, ComplementaryUpdate) {
  MagnetOFuseSettings s;
  s.fixed_alpha = 0.25;
  MagnetOFuse f(s);
  EXPECT_FALSE(f.step(10, std::nullopt));
  ASSERT_TRUE(f.step(0, MagFix{0, Vec3(0, 0, 0), Vec3::UnitX()}));
  // P = a P_mag + (1 - a)(P_prev + D): D = 100 counts * dx_coef = 3.5 mm along x.
  f.step(100, MagFix{0, Vec3(0.01, 0, 0), Vec3::UnitX()});
  EXPECT_NEAR(f.position().x(), 0.25 * 0.01 + 0.75 * 100 * kMPerCount, 1e-15);
  EXPECT_DOUBLE_EQ(f.alpha(), 0.25);
}

TEST(FuseTrack, FusionBeatsNoisyFixesAndAgingRemovesTheLag) {
  const int n = 1500;  // 30 s (the fusion alone: positions need not stay over the belt)
  const auto belt = camera_run(n);
  magnetic::SplitMix64 rng(3);
  std::vector<MagFix> fixes;
  std::vector<std::size_t> at;
  double mag_err2 = 0.0;
  for (int k = 4; k < n; k += 5) {
    const double t = (k - 2) * kDt;  // window mean of samples k-4 .. k
    const Vec3 noise = 0.003 * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
    fixes.push_back(MagFix{t, truth_at(t) + noise, kDir});
    at.push_back(static_cast<std::size_t>(k));
    mag_err2 += noise.squaredNorm();
  }
  const double mag_rms = std::sqrt(mag_err2 / static_cast<double>(fixes.size()));
  MagnetOFuseSettings s;
  const auto fused = fuse_track(belt, fixes, at, s, TrackKind::kMagnetOFuse);
  ASSERT_EQ(fused.size(), static_cast<std::size_t>(n - 4));
  double e2 = 0.0;
  int cnt = 0;
  for (const auto& t : fused) {
    if (t.t_s < 5.0) continue;  // after the filter settled
    e2 += (t.p_m - truth_at(t.t_s)).squaredNorm();
    ++cnt;
    EXPECT_GE(t.alpha, s.alpha_min);
    EXPECT_LE(t.alpha, s.alpha_max);
  }
  const double fused_rms = std::sqrt(e2 / cnt);
  EXPECT_LT(fused_rms, 0.5 * mag_rms) << "fused " << fused_rms << " magnetic " << mag_rms;

  // Exact fixes at the window mean: with aging the fused track has no lag at all.
  for (auto& f : fixes) f.p_m = truth_at(f.t_s);
  for (const auto& t : fuse_track(belt, fixes, at, s, TrackKind::kMagnetOFuse))
    EXPECT_LT((t.p_m - truth_at(t.t_s)).norm(), 1e-9) << t.t_s;
  s.age_fix_by_odometry = false;
  double worst = 0.0;
  for (const auto& t : fuse_track(belt, fixes, at, s, TrackKind::kMagnetOFuse))
    worst = std::max(worst, (t.p_m - truth_at(t.t_s)).norm());
  EXPECT_GT(worst, 0.5e-3);  // without aging the held fix drags the track back
}

TEST(FuseTrack, OdometryMagIsPureDeadReckoning) {
  const auto belt = camera_run(300);
  std::vector<MagFix> fixes{MagFix{0.04, truth_at(0.04) + Vec3(0.002, 0, 0), kDir},
                            MagFix{0.14, truth_at(0.14) + Vec3(-0.05, 0, 0), kDir}};  // a bad later fix
  const auto odo = fuse_track(belt, fixes, {4, 9}, MagnetOFuseSettings{}, TrackKind::kOdometryMag);
  ASSERT_EQ(odo.size(), 296u);
  for (const auto& t : odo) {  // only the first fix's offset remains: later fixes give heading only
    EXPECT_LT((t.p_m - (truth_at(t.t_s) + Vec3(0.002, 0, 0))).norm(), 1e-12) << t.t_s;
    EXPECT_TRUE(std::isnan(t.alpha));
  }
}

TEST(Method2, WholeChainOnSyntheticBeltData) {
  const auto belt = camera_run(300, 1.0e-6);  // 6 s (10 cm over the belt), 1 uT noise
  Method2Settings s;
  std::vector<std::string> warnings;
  for (Method2 m : {Method2::kMagnetic, Method2::kMagnetOFuse, Method2::kOdometryMag}) {
    const auto track = localize_method2(belt, s, m, &warnings);
    ASSERT_FALSE(track.empty());
    double worst = 0.0;
    for (const auto& t : track) worst = std::max(worst, (t.p_m - truth_at(t.t_s)).norm());
    EXPECT_LT(worst, 2e-3) << static_cast<int>(m);
    EXPECT_EQ(track.size(), m == Method2::kMagnetic ? 60u : 296u);
  }
  EXPECT_TRUE(warnings.empty());
}

}  // namespace
}  // namespace wf::golden::fusion
