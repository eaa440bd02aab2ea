// PSO and Levenberg-Marquardt on noise-free synthetic readings from the dipole model itself.
#include "golden/algorithms/magnetic/lm.hpp"
#include "golden/algorithms/magnetic/problem.hpp"
#include "golden/algorithms/magnetic/pso.hpp"
#include "golden/algorithms/magnetic/settings.hpp"
#include "tests/magnetic/synthetic.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace wf::golden::magnetic {
namespace {

using testing::angle_deg;
using testing::random_pose;
using testing::synth_fields;

constexpr double kPosGoal_m = 1e-4;   // goal (docs/magnetic.md): position error < 0.1 mm
constexpr double kAngleGoal_deg = 0.1;  // goal: moment direction < 0.1 deg

MagnetPose perturbed(const MagnetPose& p, SplitMix64& rng, double dp_m, double dh) {
  MagnetPose q = p;
  q.p_m += dp_m * Vec3(2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1);
  q.h = (p.h + dh * Vec3(2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1)).normalized();
  return q;
}

TEST(TangentBasis, OrthonormalRightHanded) {
  SplitMix64 rng(1);
  for (int i = 0; i < 100; ++i) {
    const Vec3 h = random_pose(rng, 1.0).h;
    Vec3 e1, e2;
    tangent_basis(h, &e1, &e2);
    EXPECT_NEAR(e1.dot(h), 0.0, 1e-14);
    EXPECT_NEAR(e2.dot(h), 0.0, 1e-14);
    EXPECT_NEAR(e1.dot(e2), 0.0, 1e-14);
    EXPECT_NEAR(e1.cross(e2).dot(h), 1.0, 1e-14);
  }
}

class LmNoiseFree : public ::testing::TestWithParam<std::tuple<PairMode, bool>> {};

TEST_P(LmNoiseFree, WarmStartReachesTheGoals) {
  const auto [mode, estimate] = GetParam();
  const auto sensors = thesis_sensor_positions_m();
  const LmSettings lm;
  SplitMix64 rng(11);
  const double bt = dipole_constant_Tm3(1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const MagnetPose truth = random_pose(rng, estimate ? bt * (0.5 + rng.uniform()) : bt);
    const Problem p(sensors, synth_fields(sensors, truth), std::vector<bool>(9, true), mode);
    MagnetPose start = perturbed(truth, rng, 0.005, 0.2);  // 5 mm, ~10 deg away: a warm start
    start.bt_Tm3 = bt;
    const LmResult r = run_lm(p, start, lm, estimate);
    EXPECT_EQ(r.status, LmStatus::kConverged) << trial;
    EXPECT_LT((r.pose.p_m - truth.p_m).norm(), kPosGoal_m) << trial;
    EXPECT_LT(angle_deg(r.pose.h, truth.h), kAngleGoal_deg) << trial;
    EXPECT_NEAR(r.pose.h.norm(), 1.0, 1e-12);
    if (estimate) {
      EXPECT_NEAR(r.pose.bt_Tm3, truth.bt_Tm3, 1e-3 * truth.bt_Tm3) << trial;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, LmNoiseFree,
                         ::testing::Combine(::testing::Values(PairMode::kAll, PairMode::kAdjacent),
                                            ::testing::Bool()));

TEST(Pso, IsDeterministicForASeed) {
  const auto sensors = thesis_sensor_positions_m();
  SplitMix64 rng(2);
  const MagnetPose truth = random_pose(rng, 1e-7);
  const Problem p(sensors, synth_fields(sensors, truth), std::vector<bool>(9, true), PairMode::kAll);
  PsoSettings s;
  s.particles = 40;
  s.iterations = 40;
  const PsoResult a = run_pso(p, s, false, 1e-7, 99), b = run_pso(p, s, false, 1e-7, 99);
  EXPECT_EQ(a.pose.p_m, b.pose.p_m);
  EXPECT_EQ(a.cost_T2, b.cost_T2);
  EXPECT_EQ(a.evaluations, 40 * 41);
}

TEST(Pso, StaysInsideTheBounds) {
  const auto sensors = thesis_sensor_positions_m();
  // Truth outside the box: the swarm must end on the wall, not beyond it.
  const MagnetPose truth{Vec3(0.05, 0.05, 0.20), Vec3::UnitZ(), 1e-7};
  const Problem p(sensors, synth_fields(sensors, truth), std::vector<bool>(9, true), PairMode::kAll);
  const PsoSettings s;
  const PsoResult r = run_pso(p, s, false, 1e-7, 5);
  for (int d = 0; d < 3; ++d) {
    EXPECT_GE(r.pose.p_m(d), s.lower[static_cast<std::size_t>(d)]);
    EXPECT_LE(r.pose.p_m(d), s.upper[static_cast<std::size_t>(d)]);
  }
  EXPECT_NEAR(r.pose.p_m.z(), 0.15, 0.01);
}

}  // namespace
}  // namespace wf::golden::magnetic
