// The robot arm's hold errors (golden/testbed/arm_hold, docs/testbed.md "Error mechanisms"): the wander's
// RMS and memory are what is configured, the backlash lags along the last motion and keeps it at rest,
// the drag lag grows with speed up to its cap and springs back at rest, all are off by default, and only the
// belt sees them.
#include "golden/testbed/arm_hold.hpp"
#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace wf::golden {
namespace {

constexpr double kDt_s = 0.02;  // the belt's sample period

// A short rest above the belt, the stationary experiment's pose.
constexpr const char* kRest = R"(
[scenario]
name = "rest"
duration_s = 2.0
seed = 3
[path]
type = "line"
start_m = [0.05, 0.05, 0.07]
direction = [1.0, 0.0, 0.0]
length_m = 0.05
[[motion]]
type = "stationary"
duration_s = 2.0
)";

TEST(ArmHold, WanderHasTheConfiguredRmsAndCorrelationTime) {
  ArmHoldSettings s;
  s.jitter_rms_m = 1e-3;
  s.jitter_corr_s = 0.2;
  Rng rng(7);
  ArmHold arm(s, kDt_s, rng);
  ASSERT_TRUE(arm.active());
  // 100 000 samples span 10 000 correlation times: the RMS is known to ~1 %, the lag-1 correlation to ~0.01.
  const int n = 100000;
  double sum2 = 0.0, lag1 = 0.0;
  Vec3 prev = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    arm.step(Vec3::Zero(), 0.0, rng);
    const Vec3 w = arm.wander();
    sum2 += w.squaredNorm();
    if (k > 0) lag1 += w.dot(prev);
    prev = w;
    EXPECT_EQ(arm.lag(), Vec3::Zero());
  }
  const double var = sum2 / (3.0 * n);
  EXPECT_NEAR(std::sqrt(var), 1e-3, 0.05e-3);
  EXPECT_NEAR(lag1 / (3.0 * (n - 1)) / var, std::exp(-kDt_s / 0.2), 0.02);
}

TEST(ArmHold, BacklashLagsAlongTheLastMotionAndStaysAtRest) {
  ArmHoldSettings s;
  s.backlash_m = 2e-3;
  Rng rng(1);
  ArmHold arm(s, kDt_s, rng);
  arm.step(Vec3::Zero(), 0.0, rng);
  EXPECT_EQ(arm.lag(), Vec3::Zero());  // never moved: no lag yet
  const Vec3 forward(0.01, 0.0, 0.0);
  arm.step(forward, 0.01, rng);
  EXPECT_LT((arm.lag() - Vec3(-1e-3, 0.0, 0.0)).norm(), 1e-15);
  arm.step(Vec3::Zero(), 0.0, rng);  // stopped: the drives stay where the last motion left them
  EXPECT_LT((arm.lag() - Vec3(-1e-3, 0.0, 0.0)).norm(), 1e-15);
  arm.step(Vec3(0.0, 0.0, 0.0), 0.0, rng);
  arm.step(-forward, 0.01, rng);  // reversed
  EXPECT_LT((arm.lag() - Vec3(1e-3, 0.0, 0.0)).norm(), 1e-15);
  arm.step(Vec3(0.0, 0.05, 0.0), 0.0, rng);  // moved by hand (gut or belt motion): no drive turned
  EXPECT_LT((arm.lag() - Vec3(1e-3, 0.0, 0.0)).norm(), 1e-15);
  EXPECT_EQ(arm.wander(), Vec3::Zero());
}

TEST(ArmHold, DragLagSaturatesWithSpeedAndSpringsBackAtRest) {
  Rng rng(1);
  ArmHold arm(ArmHoldSettings{.drag_max_m = 3e-3, .drag_speed_mps = 0.01}, kDt_s, rng);
  ASSERT_TRUE(arm.active());
  EXPECT_EQ(arm.lag(), Vec3::Zero());  // the drag is not the backlash
  // Along the motion, behind it, by drag_max * (1 - exp(-v / v_drag)): Table 6.1's speeds 0.5 ... 7 cm/s.
  double prev = 0.0;
  for (const double v : {0.005, 0.01, 0.02, 0.03, 0.07}) {
    arm.step(Vec3(0.0, v, 0.0), v, rng);
    const double expect = 3e-3 * (1.0 - std::exp(-v / 0.01));
    EXPECT_LT((arm.drag() - Vec3(0.0, -expect, 0.0)).norm(), 1e-15) << v;
    EXPECT_GT(expect, prev);
    prev = expect;
  }
  EXPECT_LT(arm.drag().norm(), 3e-3);  // capped by the grabber's clearance
  EXPECT_GT(arm.drag().norm(), 0.99 * 3e-3);  // saturated at 7 cm/s = 7 saturation speeds
  // Over a back-and-forth move at 1 cm/s the lag averages to zero along the track, its size to 1 - 1/e.
  Vec3 sum = Vec3::Zero();
  double size = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double dir = k < 50 ? 1.0 : -1.0;
    arm.step(Vec3(dir * 0.01, 0.0, 0.0), 0.01, rng);
    sum += arm.drag();
    size += arm.drag().norm();
  }
  EXPECT_LT(sum.norm() / 100.0, 1e-15);
  EXPECT_NEAR(size / 100.0, 3e-3 * (1.0 - std::exp(-1.0)), 1e-15);
  arm.step(Vec3::Zero(), 0.0, rng);  // stopped: nothing slides, the capsule springs back
  EXPECT_EQ(arm.drag(), Vec3::Zero());
  arm.step(Vec3(0.0, 0.05, 0.0), 0.0, rng);  // moved by hand: no drive turned, nothing slides on the tray
  EXPECT_EQ(arm.drag(), Vec3::Zero());
  EXPECT_EQ(arm.wander(), Vec3::Zero());
}

TEST(ArmHold, OffByDefault) {
  Rng rng(1);
  EXPECT_FALSE(ArmHold(ArmHoldSettings{}, kDt_s, rng).active());
  const Scenario sc = parse_scenario(kRest, "rest.toml");
  EXPECT_EQ(sc.capsule.holder.jitter_rms_m, 0.0);
  EXPECT_EQ(sc.capsule.holder.backlash_m, 0.0);
  EXPECT_EQ(sc.capsule.holder.drag_max_m, 0.0);
  Scenario dragged = sc;
  apply_scenario_overlay(dragged, "[capsule]\nholder_drag_max_m = 0.002\nholder_drag_speed_mps = 0.02\n", "overlay.toml");
  EXPECT_DOUBLE_EQ(dragged.capsule.holder.drag_max_m, 0.002);
  EXPECT_DOUBLE_EQ(dragged.capsule.holder.drag_speed_mps, 0.02);
}


TEST(ArmHold, OnlyTheBeltSeesTheWander) {
  Scenario still = parse_scenario(kRest, "rest.toml");
  Scenario held = still;
  apply_scenario_overlay(held, "[capsule]\nholder_jitter_rms_m = 0.001\nholder_jitter_corr_s = 0.1\n", "overlay.toml");
  EXPECT_DOUBLE_EQ(held.capsule.holder.jitter_rms_m, 0.001);
  EXPECT_DOUBLE_EQ(held.capsule.holder.jitter_corr_s, 0.1);
  const RunData a = simulate(still, 3);
  const RunData b = simulate(held, 3);
  ASSERT_EQ(a.belt.size(), b.belt.size());
  std::size_t belt_differs = 0;
  for (std::size_t k = 0; k < a.belt.size(); ++k) {
    EXPECT_EQ(a.truth[k].p_belt_m, b.truth[k].p_belt_m) << k;
    EXPECT_EQ(a.capsule[k].cameras.size(), b.capsule[k].cameras.size());
    for (std::size_t c = 0; c < a.capsule[k].cameras.size(); ++c) {
      EXPECT_EQ(a.capsule[k].cameras[c].dx, b.capsule[k].cameras[c].dx) << k;
      EXPECT_EQ(a.capsule[k].cameras[c].dy, b.capsule[k].cameras[c].dy) << k;
    }
    for (std::size_t i = 0; i < a.belt[k].b_T.size(); ++i) belt_differs += a.belt[k].b_T[i] != b.belt[k].b_T[i] ? 1 : 0;
  }
  // 1 mm of wander moves the magnet's field by ~10 uT per mm at 7 cm, far above the 0.06 uT LSB.
  EXPECT_GT(belt_differs, a.belt.size() * 9 / 2);
}

}  // namespace
}  // namespace wf::golden
