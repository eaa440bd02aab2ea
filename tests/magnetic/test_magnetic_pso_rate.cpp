// PSO global-minimum rate (goal: >= 99 % of seeded trials, docs/magnetic.md), thesis settings 150 x 150.
// Label "slow": 1200 full PSO runs; not repeated under the sanitizers.
#include "golden/algorithms/magnetic/lm.hpp"
#include "golden/algorithms/magnetic/problem.hpp"
#include "golden/algorithms/magnetic/pso.hpp"
#include "golden/algorithms/magnetic/settings.hpp"
#include "tests/magnetic/synthetic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace wf::golden::magnetic {
namespace {

using testing::angle_deg;
using testing::random_pose;
using testing::synth_fields;

constexpr double kPosGoal_m = 1e-4;     // position error < 0.1 mm
constexpr double kAngleGoal_deg = 0.1;  // moment direction < 0.1 deg

// Goal (docs/magnetic.md): from random seeds the PSO (thesis settings, 150 x 150) finds the global minimum in >= 99 %
// of trials. "Found" = its answer lies in the global basin: LM polishing from it reaches the truth.
struct RateCase {
  PairMode mode;
  bool estimate;
  bool profile;  // search the strength-profiled cost
  const char* name;
  int min_found;
};

class PsoGlobalRate : public ::testing::TestWithParam<RateCase> {};

TEST_P(PsoGlobalRate, FindsTheGlobalMinimum) {
  const RateCase rc = GetParam();
  const auto sensors = thesis_sensor_positions_m();
  const PsoSettings s;
  const LmSettings lm;
  SplitMix64 rng(20261213);
  const double bt = dipole_constant_Tm3(1.0);
  const int trials = 300;
  int found = 0;
  double worst_pso_mm = 0.0, sum_pso_mm = 0.0;
  for (int t = 0; t < trials; ++t) {
    const MagnetPose truth = random_pose(rng, rc.estimate ? bt * (0.5 + rng.uniform()) : bt);
    const Problem p(sensors, synth_fields(sensors, truth), std::vector<bool>(9, true), rc.mode);
    PsoResult g = run_pso(p, s, rc.estimate || rc.profile, bt, rng.next());
    if (!rc.estimate) g.pose.bt_Tm3 = bt;
    const LmResult r = run_lm(p, g.pose, lm, rc.estimate);
    const double e_pso = (g.pose.p_m - truth.p_m).norm() * 1e3;
    worst_pso_mm = std::max(worst_pso_mm, e_pso);
    sum_pso_mm += e_pso;
    if ((r.pose.p_m - truth.p_m).norm() < kPosGoal_m && angle_deg(r.pose.h, truth.h) < kAngleGoal_deg) {
      ++found;
    } else {
      std::printf("  miss: truth (%.1f %.1f %.1f) cm h (%.2f %.2f %.2f); PSO (%.1f %.1f %.1f) cost %.3g vs signal %.3g\n",
                  truth.p_m.x() * 100, truth.p_m.y() * 100, truth.p_m.z() * 100, truth.h.x(), truth.h.y(),
                  truth.h.z(), g.pose.p_m.x() * 100, g.pose.p_m.y() * 100, g.pose.p_m.z() * 100, g.cost_T2,
                  p.measurement_cost());
    }
  }
  std::printf("[ %s ] PSO global rate %d/%d; PSO-only error mean %.3f mm, worst %.3f mm\n", rc.name, found,
              trials, sum_pso_mm / trials, worst_pso_mm);
  EXPECT_GE(found, rc.min_found);
}

INSTANTIATE_TEST_SUITE_P(Modes, PsoGlobalRate,
                         ::testing::Values(RateCase{PairMode::kAll, false, true, "all pairs, known m", 297},
                                           RateCase{PairMode::kAdjacent, false, true, "adjacent pairs, known m", 297},
                                           RateCase{PairMode::kAll, true, true, "all pairs, estimated m", 297},
                                           // The thesis's plain cost with the known strength, for the record:
                                           // it misses about 1 %, which is why profile_strength is the default.
                                           RateCase{PairMode::kAll, false, false, "all pairs, known m, unprofiled", 290}));

}  // namespace
}  // namespace wf::golden::magnetic
