// Scenario files: every file in golden/scenarios loads; bad files are rejected with file, line and key.
#include "golden/testbed/kinematics.hpp"
#include "golden/testbed/scenario.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

namespace wf::golden {
namespace {

const std::filesystem::path kScenarioDir = "golden/scenarios";

TEST(Scenarios, EveryIssueScenarioExistsAndLoads) {
  const std::set<std::string> expected = {
      "stationary_60s", "line_150mm", "line_300mm", "line_600mm", "line_600mm_disturbed", "l_shape", "peristalsis_150mm",
      "speed_5mm_s", "speed_10mm_s", "speed_20mm_s", "speed_30mm_s", "speed_40mm_s", "speed_50mm_s",
      "speed_60mm_s", "speed_70mm_s", "tracks_3d_1", "tracks_3d_2", "tracks_3d_3", "tracks_3d_4",
      "gut_motion_return", "gut_motion_shift", "belt_motion_1", "belt_motion_2", "belt_motion_3",
      "relative_motion_m1", "calib_rotation", "exam_8h"};
  std::set<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarioDir)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario sc = load_scenario(entry.path());
    EXPECT_EQ(sc.info.name, entry.path().stem().string());
    Rng rng(1);
    const Kinematics kin(sc, rng);
    EXPECT_GT(kin.path().length(), 0.0);
    found.insert(sc.info.name);
  }
  for (const auto& name : expected) EXPECT_TRUE(found.count(name)) << "missing scenario " << name;
}

// The bench's one capsule and belt (docs/testbed.md, "The scenarios"): calib_rotation calibrates every other
// scenario's devices only if they all name the same device seed.
TEST(Scenarios, EveryScenarioNamesTheBenchsOneDevice) {
  const std::optional<std::uint64_t> bench = load_scenario(kScenarioDir / "calib_rotation.toml").info.device_seed;
  ASSERT_TRUE(bench.has_value());
  for (const auto& entry : std::filesystem::directory_iterator(kScenarioDir)) {
    if (entry.path().extension() != ".toml") continue;
    EXPECT_EQ(load_scenario(entry.path()).info.device_seed, bench) << entry.path().string();
  }
}

TEST(Scenarios, Tracks3dStayInTheWorkspaceAboveTheBelt) {
  for (int i = 1; i <= 4; ++i) {
    const Scenario sc = load_scenario(kScenarioDir / ("tracks_3d_" + std::to_string(i) + ".toml"));
    Rng rng(1);
    const Kinematics kin(sc, rng);
    for (int k = 0; k <= 200; ++k) {
      const Vec3 p = kin.path().at(kin.path().length() * k / 200.0).p;
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(p[a], -0.03) << "tracks_3d_" << i;
        EXPECT_LE(p[a], 0.15) << "tracks_3d_" << i;
      }
      EXPECT_GT(p.z(), 0.03) << "tracks_3d_" << i;  // above the belt, clear of the sensors
    }
    // The motion covers the whole track within the run.
    EXPECT_NEAR(kin.motion().arc(sc.info.duration_s), kin.path().length(), 1e-9) << "tracks_3d_" << i;
  }
}

TEST(Scenarios, ExamIsEightHoursOfAWindingPath) {
  const Scenario sc = load_scenario(kScenarioDir / "exam_8h.toml");
  EXPECT_DOUBLE_EQ(sc.info.duration_s * sc.info.sample_rate_hz, 1.44e6);
  Rng rng(derive_seed(sc.info.seed, "motion"));
  const Kinematics kin(sc, rng);
  EXPECT_GE(kin.path().length(), 5.0);
  EXPECT_LE(kin.path().length(), 7.0);
  EXPECT_GT(kin.motion().moves().size(), 50U);
}

/// Expects parse_scenario(text) to throw a ScenarioError whose message has all of `parts`.
void expect_rejected(const std::string& text, std::initializer_list<std::string> parts) {
  try {
    (void)parse_scenario(text, "bad.toml");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

const std::string kGood = R"([scenario]
name = "x"
duration_s = 1.0

[path]
type = "line"
length_m = 0.1
)";

TEST(Scenarios, MinimalFileLoadsWithDefaults) {
  const Scenario sc = parse_scenario(kGood, "good.toml");
  EXPECT_EQ(sc.info.name, "x");
  EXPECT_EQ(sc.belt.positions_m.size(), 9U);
  EXPECT_EQ(sc.camera.count, 4);
}

TEST(Scenarios, UnknownKeyIsRejectedWithFileLineAndKey) {
  expect_rejected(kGood + "colour = \"red\"\n", {"bad.toml:8:", "path.colour", "unknown key"});
  expect_rejected(kGood + "[sensors.belt]\nnoise_rms_uT = 0.3\nnoize = 1\n", {"bad.toml:10:", "sensors.belt.noize"});
  expect_rejected(kGood + "[bogus]\n", {"bad.toml:8:", "bogus"});
  // A key that exists for another path type is unknown for this one.
  expect_rejected(kGood + "radius_m = 0.1\n", {"bad.toml:8:", "path.radius_m"});
}

TEST(Scenarios, WrongTypeIsRejectedWithFileLineAndKey) {
  expect_rejected("[scenario]\nname = \"x\"\nduration_s = \"long\"\n[path]\nlength_m = 0.1\n",
                  {"bad.toml:3:", "scenario.duration_s", "expected a number"});
  expect_rejected(kGood + "[capsule]\nmagnet = 1\n", {"bad.toml:9:", "capsule.magnet", "true or false"});
  expect_rejected(kGood + "[[motion]]\ntype = \"constant\"\ndistance_m = [1]\n",
                  {"bad.toml:10:", "motion[0].distance_m"});
  expect_rejected(kGood + "[sensors.camera]\ncount = 1.5\n", {"bad.toml:9:", "sensors.camera.count", "integer"});
}

TEST(Scenarios, OutOfRangeIsRejectedWithFileLineAndKey) {
  expect_rejected(kGood + "[sensors.camera]\ncount = 0\n", {"bad.toml:9:", "sensors.camera.count", "out of range"});
  expect_rejected(kGood + "[link]\nextra_loss = 1.5\n", {"bad.toml:9:", "link.extra_loss", "out of range"});
  expect_rejected("[scenario]\nname = \"x\"\nduration_s = -1\n[path]\nlength_m = 0.1\n",
                  {"bad.toml:3:", "scenario.duration_s"});
  expect_rejected(kGood + "[sensors.imu]\naccel_full_scale_g = 3\n", {"bad.toml:9:", "sensors.imu.accel_full_scale_g"});
  expect_rejected(kGood + "[[gut_motion]]\ntype = \"wobble\"\n", {"bad.toml:9:", "gut_motion[0].type"});
}

TEST(Scenarios, DisturbancesAreReadCheckedAndNoneByDefault) {
  EXPECT_TRUE(parse_scenario(kGood, "good.toml").ambient.disturbances.empty());
  EXPECT_TRUE(load_scenario(kScenarioDir / "line_600mm.toml").ambient.disturbances.empty());
  const Scenario sc = parse_scenario(kGood + "[[sensors.ambient.disturbance]]\nposition_m = [0.3, 0.25, 0.07]\n"
                                             "moment_Am2 = [0, 0.5, 0]\n[[sensors.ambient.disturbance]]\n"
                                             "position_m = [1, 2, 3]\nmoment_Am2 = [-1, 0, 2]\n",
                                     "good.toml");
  ASSERT_EQ(sc.ambient.disturbances.size(), 2U);
  EXPECT_EQ(sc.ambient.disturbances[0].position_m, Vec3(0.3, 0.25, 0.07));
  EXPECT_EQ(sc.ambient.disturbances[0].moment_Am2, Vec3(0.0, 0.5, 0.0));
  EXPECT_EQ(sc.ambient.disturbances[1].moment_Am2, Vec3(-1.0, 0.0, 2.0));
  expect_rejected(kGood + "[[sensors.ambient.disturbance]]\nposition_m = [0, 0, 0]\n",
                  {"bad.toml:", "sensors.ambient.disturbance[0].moment_Am2", "missing"});
  expect_rejected(kGood + "[[sensors.ambient.disturbance]]\nposition_m = [0, 0, 0]\nmoment_Am2 = [0, 2000, 0]\n",
                  {"bad.toml:10:", "sensors.ambient.disturbance[0].moment_Am2", "out of range"});
  expect_rejected(kGood + "[[sensors.ambient.disturbance]]\nposition_m = [0, 0, 0]\nmoment_Am2 = [0, 1, 0]\n"
                          "strength = 1\n",
                  {"bad.toml:11:", "sensors.ambient.disturbance[0].strength", "unknown key"});
  // An overlay that lists disturbances replaces the scenario's; one that lists none keeps them.
  Scenario overlaid = sc;
  apply_scenario_overlay(overlaid, "[sensors.ambient]\nmains_rms_uT = 1\n", "overlay.toml");
  EXPECT_EQ(overlaid.ambient.disturbances.size(), 2U);
  apply_scenario_overlay(overlaid, "[[sensors.ambient.disturbance]]\nposition_m = [0, 0, 1]\nmoment_Am2 = [0, 0, 1]\n",
                         "overlay.toml");
  ASSERT_EQ(overlaid.ambient.disturbances.size(), 1U);
  EXPECT_EQ(overlaid.ambient.disturbances[0].position_m, Vec3(0.0, 0.0, 1.0));
}

TEST(Scenarios, MissingAndSyntaxErrorsNameTheFile) {
  expect_rejected("[path]\nlength_m = 0.1\n", {"bad.toml:", "scenario"});
  expect_rejected("[scenario]\nname = \"x\"\n[path]\nlength_m = 0.1\n", {"bad.toml:", "scenario.duration_s", "missing"});
  expect_rejected("[scenario\nname = 1\n", {"bad.toml:1:", "syntax"});
  EXPECT_THROW((void)load_scenario("golden/scenarios/does_not_exist.toml"), ScenarioError);
}

}  // namespace
}  // namespace wf::golden
