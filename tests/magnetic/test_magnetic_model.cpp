// Dipole field (eq 5.1-5.3), its analytic Jacobian, and the pairwise-difference residuals (eq 5.5-5.9).
#include "golden/algorithms/magnetic/dipole.hpp"
#include "golden/algorithms/magnetic/problem.hpp"
#include "golden/algorithms/magnetic/settings.hpp"
#include "tests/magnetic/synthetic.hpp"

#include <gtest/gtest.h>

namespace wf::golden::magnetic {
namespace {

using testing::random_pose;
using testing::synth_fields;

TEST(Dipole, OnAxisAndEquatorialValues) {
  // On the axis B = 2 bt / r^3 along h; in the equatorial plane B = -bt / r^3 h (eq 5.1).
  const double bt = 1e-7, r = 0.08;
  const Vec3 h = Vec3::UnitZ();
  const Vec3 axis = dipole_field(Vec3(0, 0, r), Vec3::Zero(), h, bt);
  EXPECT_NEAR(axis.z(), 2 * bt / (r * r * r), 1e-15);
  EXPECT_NEAR(axis.head<2>().norm(), 0.0, 1e-18);
  const Vec3 eq = dipole_field(Vec3(r, 0, 0), Vec3::Zero(), h, bt);
  EXPECT_NEAR(eq.z(), -bt / (r * r * r), 1e-15);
}

TEST(Dipole, MatchesEquation53ComponentForm) {
  const Vec3 s(0.1, 0.05, 0.0), a(0.03, 0.07, 0.06);
  const Vec3 h = Vec3(0.3, -0.5, 0.8).normalized();
  const double bt = 1.3e-7;
  const Vec3 P = s - a;
  const double r = P.norm();
  const double dot = h.x() * P.x() + h.y() * P.y() + h.z() * P.z();
  const Vec3 b = dipole_field(s, a, h, bt);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(b(k), bt * (3 * dot * P(k) / std::pow(r, 5) - h(k) / std::pow(r, 3)), 1e-16);
}

TEST(Dipole, JacobianMatchesCentralDifferences) {
  SplitMix64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const MagnetPose p = random_pose(rng, 1e-7);
    const Vec3 s(0.05 * (trial % 3), 0.05 * ((trial / 3) % 3), 0.0);
    const DipoleJacobian j = dipole_field_jacobian(s, p.p_m, p.h, p.bt_Tm3);
    EXPECT_TRUE(j.b_T.isApprox(dipole_field(s, p.p_m, p.h, p.bt_Tm3), 1e-14));
    const double e = 1e-7;
    for (int c = 0; c < 3; ++c) {
      const Vec3 d = Vec3::Unit(c) * e;
      const Vec3 fd_pos = (dipole_field(s, p.p_m + d, p.h, p.bt_Tm3) - dipole_field(s, p.p_m - d, p.h, p.bt_Tm3)) / (2 * e);
      const Vec3 fd_h = (dipole_field(s, p.p_m, p.h + d, p.bt_Tm3) - dipole_field(s, p.p_m, p.h - d, p.bt_Tm3)) / (2 * e);
      EXPECT_LT((j.d_pos.col(c) - fd_pos).norm(), 1e-6 * j.d_pos.norm()) << trial << " col " << c;
      EXPECT_LT((j.d_h.col(c) - fd_h).norm(), 1e-6 * j.d_h.norm()) << trial << " col " << c;
    }
  }
}

TEST(Problem, CompactCostEqualsExplicitPairSum) {
  const auto sensors = thesis_sensor_positions_m();
  SplitMix64 rng(3);
  const MagnetPose truth = random_pose(rng, 1e-7);
  const auto meas = synth_fields(sensors, truth);
  const Problem all(sensors, meas, std::vector<bool>(9, true), PairMode::kAll);
  EXPECT_EQ(all.pair_count(), 36);
  for (int trial = 0; trial < 20; ++trial) {
    const MagnetPose q = random_pose(rng, 0.8e-7);
    double explicit_sum = 0.0;
    for (int i = 0; i < 9; ++i)
      for (int j = i + 1; j < 9; ++j) {
        const Vec3 dm = meas[static_cast<std::size_t>(i)] - meas[static_cast<std::size_t>(j)];
        const Vec3 df = dipole_field(sensors[static_cast<std::size_t>(i)], q.p_m, q.h, q.bt_Tm3) -
                        dipole_field(sensors[static_cast<std::size_t>(j)], q.p_m, q.h, q.bt_Tm3);
        explicit_sum += (dm - df).squaredNorm();  // eq 5.8, summed as eq 5.9
      }
    EXPECT_NEAR(all.cost(q.p_m, q.h, q.bt_Tm3), explicit_sum, 1e-12 * explicit_sum);
    ResidualJacobian rj;
    all.residuals(q, &rj, false);
    EXPECT_NEAR(rj.r.squaredNorm(), explicit_sum, 1e-12 * explicit_sum);
  }
  // The O(N) form cancels N^2 |mean f|^2 terms: zero to ~1e-13 of the signal.
  EXPECT_NEAR(all.cost(truth.p_m, truth.h, truth.bt_Tm3), 0.0, 1e-12 * all.measurement_cost());
}

TEST(Problem, BackgroundFieldCancels) {
  const auto sensors = thesis_sensor_positions_m();
  SplitMix64 rng(4);
  const MagnetPose truth = random_pose(rng, 1e-7);
  for (PairMode mode : {PairMode::kAll, PairMode::kAdjacent}) {
    const Problem a(sensors, synth_fields(sensors, truth, Vec3::Zero()), std::vector<bool>(9, true), mode);
    const Problem b(sensors, synth_fields(sensors, truth, Vec3(40e-6, -30e-6, 55e-6)), std::vector<bool>(9, true), mode);
    const MagnetPose q = random_pose(rng, 1e-7);
    EXPECT_NEAR(a.cost(q.p_m, q.h, q.bt_Tm3), b.cost(q.p_m, q.h, q.bt_Tm3), 1e-9 * a.cost(q.p_m, q.h, q.bt_Tm3));
  }
}

TEST(Problem, AdjacentPairsOfTheThesisGrid) {
  const auto pairs = adjacent_pairs(thesis_sensor_positions_m());
  EXPECT_EQ(pairs.size(), 12u);  // 3x3 grid: 6 horizontal + 6 vertical neighbours
  std::vector<bool> active(9, true);
  active[4] = false;  // the centre sensor has 4 neighbours
  const auto sensors = thesis_sensor_positions_m();
  const Problem p(sensors, synth_fields(sensors, MagnetPose{Vec3(0.05, 0.05, 0.05), Vec3::UnitZ(), 1e-7}), active,
                  PairMode::kAdjacent);
  EXPECT_EQ(p.pair_count(), 8);
  EXPECT_EQ(p.residual_count(), 24);
}

/// Runs `check(problem, truth, rng)` in both pair modes, each on the exact fields of a random pose of
/// strength `bt_Tm3` (T m^3) drawn from a generator seeded with `seed`, every sensor active.
template <class Check>
void for_each_pair_mode(std::uint64_t seed, double bt_Tm3, Check&& check) {
  const auto sensors = thesis_sensor_positions_m();
  SplitMix64 rng(seed);
  for (PairMode mode : {PairMode::kAll, PairMode::kAdjacent}) {
    const MagnetPose truth = random_pose(rng, bt_Tm3);
    const Problem p(sensors, synth_fields(sensors, truth), std::vector<bool>(9, true), mode);
    check(p, truth, rng);
  }
}

TEST(Problem, ProfiledStrengthRecoversTheMoment) {
  for_each_pair_mode(5, 0.73e-7, [](const Problem& p, const MagnetPose& truth, SplitMix64&) {
    double bt = 0.0;
    EXPECT_NEAR(p.cost_profiled(truth.p_m, truth.h, &bt), 0.0, 1e-12 * p.measurement_cost());
    EXPECT_NEAR(bt, truth.bt_Tm3, 1e-9 * truth.bt_Tm3);
  });
}

TEST(Problem, ResidualJacobianMatchesFiniteDifferences) {
  for_each_pair_mode(6, 1e-7, [](const Problem& p, const MagnetPose&, SplitMix64& rng) {
    const MagnetPose q = random_pose(rng, 1e-7);
    ResidualJacobian rj, plus, minus;
    p.residuals(q, &rj, true);
    for (int c = 0; c < 7; ++c) {
      MagnetPose a = q, b = q;
      const double e = c == 6 ? 1e-12 : 1e-7;
      if (c < 3) {
        a.p_m(c) += e;
        b.p_m(c) -= e;
      } else if (c < 6) {
        a.h(c - 3) += e;
        b.h(c - 3) -= e;
      } else {
        a.bt_Tm3 += e;
        b.bt_Tm3 -= e;
      }
      p.residuals(a, &plus, false);
      p.residuals(b, &minus, false);
      const Eigen::VectorXd fd = (plus.r - minus.r) / (2 * e);
      EXPECT_LT((rj.J.col(c) - fd).norm(), 1e-6 * (rj.J.col(c).norm() + 1e-30)) << "column " << c;
    }
  });
}

}  // namespace
}  // namespace wf::golden::magnetic
