// The fix policy (PSO / LM / fallback, averaging, interval) and broken-magnetometer handling.
#include "golden/algorithms/magnetic/health.hpp"
#include "golden/algorithms/magnetic/settings.hpp"
#include "golden/algorithms/magnetic/tracker.hpp"
#include "tests/magnetic/synthetic.hpp"

#include <gtest/gtest.h>

#include <functional>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace wf::golden::magnetic {
namespace {

using testing::angle_deg;
using testing::synth_fields;

constexpr double kDt = 0.02;

// The magnet moving along a line over the belt at `speed` m/s, h along the motion.
MagnetPose line_pose(double t, double speed) {
  return MagnetPose{Vec3(0.01 + speed * t, 0.04, 0.06), Vec3(1, 0.2, 0.05).normalized(), dipole_constant_Tm3(1.0)};
}

std::vector<BeltSample> line_run(double seconds, double speed, double noise_T = 0.0) {
  const auto sensors = thesis_sensor_positions_m();
  SplitMix64 rng(4);
  std::vector<BeltSample> belt;
  for (int k = 0; k * kDt < seconds; ++k) {
    BeltSample b;
    b.t_s = k * kDt;
    b.b_T = synth_fields(sensors, line_pose(b.t_s, speed));
    for (auto& v : b.b_T) v += noise_T * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
    belt.push_back(b);
  }
  return belt;
}

TEST(Tracker, PolicyScheduleAndNoiseFreeAccuracy) {
  const MagneticSettings s = thesis_magnetic_settings();
  const auto belt = line_run(12.0, 0.0);  // stationary: every window averages to the exact field
  TrackerStats st;
  std::vector<std::string> warnings;
  const auto fixes = localize_magnetic(belt, s, &warnings, &st);
  // First fix after 5 samples, then one every 100 ms (5 samples): 600 samples -> 120 fixes.
  ASSERT_EQ(fixes.size(), 120u);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(fixes[0].source, FixSource::kPso);
  EXPECT_NEAR(fixes[1].t_s - fixes[0].t_s, 0.1, 1e-9);
  EXPECT_NEAR(fixes[0].t_s, 2 * kDt, 1e-12);  // mean time of samples 0..4
  // PSO, then max_opt_cycle (50) LM fixes, then PSO again: fixes 0, 51, 102 are PSO.
  EXPECT_EQ(st.pso_runs, 3);
  EXPECT_EQ(fixes[51].source, FixSource::kPso);
  EXPECT_EQ(fixes[50].source, FixSource::kLm);
  EXPECT_EQ(st.lm_failures, 0);
  for (const auto& f : fixes) {
    EXPECT_LT((f.pose.p_m - line_pose(0, 0).p_m).norm(), 1e-4);
    EXPECT_LT(angle_deg(f.pose.h, line_pose(0, 0).h), 0.1);
  }
}

TEST(Tracker, MovingMagnetIsTrackedWithLm) {
  const MagneticSettings s = thesis_magnetic_settings();
  const double speed = 0.02;  // 2 cm/s
  const auto belt = line_run(4.0, speed, 0.2e-6);
  TrackerStats st;
  const auto fixes = localize_magnetic(belt, s, nullptr, &st);
  EXPECT_EQ(st.lm_failures, 0);
  for (const auto& f : fixes) {
    // The average of 5 samples of a linear motion is the pose at their mean time (up to the field's curvature).
    EXPECT_LT((f.pose.p_m - line_pose(f.t_s, speed).p_m).norm(), 0.5e-3) << f.t_s;
  }
}

TEST(Tracker, FailedLmFallsBackToPso) {
  MagneticSettings s = thesis_magnetic_settings();
  auto belt = line_run(2.0, 0.0);
  // The magnet jumps 6 cm at t = 1 s: LM from the old fix fails the jump check and PSO takes over.
  const auto sensors = thesis_sensor_positions_m();
  MagnetPose moved = line_pose(0, 0);
  moved.p_m += Vec3(0.06, 0.02, 0.0);
  for (auto& b : belt)
    if (b.t_s >= 1.0) b.b_T = synth_fields(sensors, moved);
  TrackerStats st;
  const auto fixes = localize_magnetic(belt, s, nullptr, &st);
  EXPECT_GE(st.lm_failures, 1);
  bool saw_fallback = false;
  for (const auto& f : fixes) saw_fallback = saw_fallback || f.source == FixSource::kPsoFallback;
  EXPECT_TRUE(saw_fallback);
  EXPECT_LT((fixes.back().pose.p_m - moved.p_m).norm(), 1e-4);
}

// A magnet outside OPT_BOUNDS: the unbounded LM polish lands outside the box; such fixes are dropped
// (counted, warned), never output, and tracking resumes when the magnet comes back (at the latest with
// the next scheduled PSO: max_opt_cycle = 50 fixes after the fallback PSO at 2 s, i.e. about 7 s).
TEST(Tracker, FixesOutsideTheBoundsAreDropped) {
  const MagneticSettings s = thesis_magnetic_settings();
  auto belt = line_run(9.0, 0.0);
  const auto sensors = thesis_sensor_positions_m();
  MagnetPose away = line_pose(0, 0);
  away.p_m = Vec3(0.30, 0.05, 0.06);  // 15 cm beyond the box's x wall
  for (auto& b : belt)
    if (b.t_s >= 2.0 && b.t_s < 4.0) b.b_T = synth_fields(sensors, away);
  TrackerStats st;
  std::vector<std::string> warnings;
  const auto fixes = localize_magnetic(belt, s, &warnings, &st);
  EXPECT_GT(st.out_of_bounds, 0);
  bool warned = false;
  for (const auto& w : warnings) warned = warned || w.find("outside the search bounds") != std::string::npos;
  EXPECT_TRUE(warned);
  for (const auto& f : fixes) {
    ASSERT_TRUE(f.pose.p_m.allFinite());
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(f.pose.p_m(d), s.pso.lower[static_cast<std::size_t>(d)] - 1e-6) << f.t_s;
      EXPECT_LE(f.pose.p_m(d), s.pso.upper[static_cast<std::size_t>(d)] + 1e-6) << f.t_s;
    }
  }
  ASSERT_FALSE(fixes.empty());
  EXPECT_GT(fixes.back().t_s, 8.5);  // tracking resumed after the magnet came back
  EXPECT_LT((fixes.back().pose.p_m - line_pose(0, 0).p_m).norm(), 1e-3);
}

// The validation table of the settings structs: settings built in code are refused by name when the
// tracker is made (the file-level table in the config loader names file, line and key).
TEST(Tracker, SettingsTableRefusesBadValuesByName) {
  struct Case {
    std::string name;                          // the setting the error must name
    std::function<void(MagneticSettings&)> spoil;  // makes the thesis settings bad in that setting
  };
  const std::vector<Case> cases = {
      {"pso.particles", [](MagneticSettings& s) { s.pso.particles = 0; }},
      {"pso.iterations", [](MagneticSettings& s) { s.pso.iterations = 2000000000; }},
      {"pso.lower[1]", [](MagneticSettings& s) { std::swap(s.pso.lower[1], s.pso.upper[1]); }},
      {"pso.upper", [](MagneticSettings& s) { s.pso.upper[0] = std::numeric_limits<double>::infinity(); }},
      {"magnet.moment_Am2", [](MagneticSettings& s) { s.magnet.moment_Am2 = 0.0; }},
      {"policy.opt_avg_sample_num", [](MagneticSettings& s) { s.policy.opt_avg_sample_num = 0; }},
      {"lm.max_jump_m", [](MagneticSettings& s) { s.lm.max_jump_m = std::nan(""); }},
      {"health.min_active_sensors", [](MagneticSettings& s) { s.health.min_active_sensors = 10; }},  // belt has 9
  };
  for (const Case& c : cases) {
    MagneticSettings s = thesis_magnetic_settings();
    c.spoil(s);
    try {
      MagneticTracker t(std::move(s));
      ADD_FAILURE() << "accepted: " << c.name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(check_settings(thesis_magnetic_settings()));
}

TEST(Health, StuckSaturatedAndMissingSensorsAreExcludedWithAWarning) {
  const MagneticSettings s = thesis_magnetic_settings();
  auto belt = line_run(3.0, 0.01, 0.3e-6);
  for (std::size_t k = 0; k < belt.size(); ++k) {
    belt[k].b_T[2] = belt[0].b_T[2];                            // sensor 2 stuck from the start
    if (k >= 50) belt[k].b_T[6] = Vec3(1.6e-3, -2e-5, 3e-5);    // sensor 6 saturated from t = 1 s
    if (k >= 100) belt[k].b_T[8] = Vec3::Zero();                // sensor 8 dead from t = 2 s
  }
  std::vector<std::string> warnings;
  const auto fixes = localize_magnetic(belt, s, &warnings, nullptr);
  auto has = [&](const std::string& what) {
    for (const auto& w : warnings)
      if (w.find(what) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("magnetometer 2: stuck, excluded"));
  EXPECT_TRUE(has("magnetometer 6: saturated, excluded"));
  EXPECT_TRUE(has("magnetometer 8: missing, excluded"));
  ASSERT_FALSE(fixes.empty());
  EXPECT_EQ(fixes.back().active_sensors, 6);
  for (const auto& f : fixes)
    if (f.t_s > 1.0) {
      EXPECT_LT((f.pose.p_m - line_pose(f.t_s, 0.01).p_m).norm(), 1e-3) << f.t_s;
    }
}

TEST(Health, AStaticSceneIsNotStuck) {
  SensorHealth h(9, 1.6e-3, HealthSettings{});
  BeltSample b;
  b.b_T = synth_fields(thesis_sensor_positions_m(), line_pose(0, 0));
  std::vector<std::string> w;
  for (std::size_t k = 0; k < 100; ++k) h.update(b, k, &w);
  EXPECT_TRUE(w.empty());
  for (int i = 0; i < 9; ++i) EXPECT_EQ(h.fault(i), SensorFault::kNone);
}

TEST(Health, TooFewSensorsSkipsTheFix) {
  const MagneticSettings s = thesis_magnetic_settings();
  auto belt = line_run(0.5, 0.0);
  for (auto& b : belt) b.b_T.resize(3);  // only 3 magnetometers in the file
  std::vector<std::string> warnings;
  TrackerStats st;
  EXPECT_TRUE(localize_magnetic(belt, s, &warnings, &st).empty());
  EXPECT_GT(st.skipped, 0);
  EXPECT_FALSE(warnings.empty());
}

TEST(Health, MoreMagnetometersThanTheSettingsIsAnError) {
  const MagneticSettings s = thesis_magnetic_settings();
  auto belt = line_run(0.5, 0.0);
  for (auto& b : belt) b.b_T.push_back(Vec3(1e-5, 0, 0));  // a 10th sensor the settings do not place
  try {
    localize_magnetic(belt, s, nullptr, nullptr);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensor_positions_cm"), std::string::npos) << e.what();
  }
}

TEST(Health, NonFiniteInputIsRejectedWithItsLine) {
  const MagneticSettings s = thesis_magnetic_settings();
  auto belt = line_run(1.0, 0.0);
  belt[7].b_T[4].y() = std::nan("");
  try {
    localize_magnetic(belt, s, nullptr, nullptr);
    FAIL() << "expected NonFiniteInput";
  } catch (const NonFiniteInput& e) {
    EXPECT_NE(std::string(e.what()).find("belt sample 7 (belt.csv line 9): mag_4_y is not finite"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace wf::golden::magnetic
