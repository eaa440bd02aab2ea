// Fixed-point chip vs float golden on the same inputs (docs/precision.md): every scenario of
// golden/scenarios/ with every chip method meets the added-error goals and raises no overflow flag.
// Method 2 takes its host fixes from the truth here (the magnetic solver is the same float code for both
// arithmetics and would only make the test slow); `wcefuse precision` uses the solver where affordable.
#include "golden/algorithms/localize/registry.hpp"
#include "golden/common/config/load.hpp"
#include "host/chip_driver/chip_driver.hpp"
#include "host/chip_driver/precision.hpp"
#include "host/chip_driver/sim_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>

namespace wf::host {
namespace {

using golden::Config;
using golden::default_config;

/// Scenario names of golden/scenarios/ (sorted), without `exam_8h` unless `long_runs`.
std::vector<std::string> scenario_names(bool long_runs) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator("golden/scenarios"))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::erase_if(names, [&](const std::string& n) { return (n == "exam_8h") != long_runs; });
  return names;
}

void expect_goals(const ScenarioPrecision& p) {
  EXPECT_FALSE(p.methods.empty());
  for (const auto& m : p.methods) {
    SCOPED_TRACE(p.scenario + " " + m.method);
    EXPECT_GT(m.rows, 100u);
    EXPECT_TRUE(meets_goals(m));
    EXPECT_LE(m.pos_mean_mm, kGoalMeanMm);
    EXPECT_LE(m.pos_max_mm, kGoalMaxMm);
    EXPECT_LE(m.heading_max_deg, kGoalHeadingDeg);
    EXPECT_EQ(m.status, 0u) << "sticky status " << m.status;
    std::printf("%-22s %-13s rows %7zu  mean %.2e mm  max %.2e mm  heading max %.2e deg\n", p.scenario.c_str(),
                m.method.c_str(), m.rows, m.pos_mean_mm, m.pos_max_mm, m.heading_max_deg);
  }
}

class FixedVsFloat : public ::testing::TestWithParam<std::string> {};

TEST_P(FixedVsFloat, EveryMethodMeetsTheGoals) {
  const SimulatedRun sim = simulate_file("golden/scenarios/" + GetParam() + ".toml");
  expect_goals(measure_precision(sim.run, default_config(), sim.has_magnet, 0));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, FixedVsFloat, ::testing::ValuesIn(scenario_names(false)),
                         [](const auto& p) { return p.param; });

TEST(ModelFixedVsFloat, FixedLocalizersAreRegisteredForTheThreeMethods) {
  register_fixed_localizers();
  for (const char* m : {"odometry-imu", "odometry-mag", "magnetofuse"})
    EXPECT_NE(golden::find_localizer(m, "fixed"), nullptr) << m;
}

TEST(ModelFixedVsFloat, UnsupportedSettingsAreRejected) {
  const golden::ImuScale imu;
  Config c = default_config();
  c.odometry.combine = "median";
  model::Datapath chip;
  EXPECT_THROW(configure_chip(chip, c, imu, golden::method1::configured_calibration(c, imu), ChipMethod::kOdometryImu),
               std::invalid_argument);
  c = default_config();
  c.capsule.imu_long_axis = {0.6, 0.8, 0};
  EXPECT_THROW(configure_chip(chip, c, imu, golden::method1::configured_calibration(c, imu), ChipMethod::kOdometryImu),
               std::invalid_argument);
  c = default_config();
  c.calibration.imu_accel_s = {{{1.0, 0.01, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
  EXPECT_THROW(configure_chip(chip, c, imu, golden::method1::configured_calibration(c, imu), ChipMethod::kOdometryImu),
               std::invalid_argument);
  c = default_config();
  EXPECT_FALSE(configure_chip(chip, c, imu, golden::method1::configured_calibration(c, imu), ChipMethod::kMagnetOFuse));
}

TEST(ModelFixedVsFloat, BrokenMagnetometerScaleIsRejected) {
  golden::ImuScale imu;
  imu.mag_T_per_lsb = 0.0;
  EXPECT_THROW(golden::method1::mag_clip_code(default_config(), imu), std::invalid_argument);
  EXPECT_EQ(golden::method1::ImuCalibration{}.mag_clip_code, std::numeric_limits<int>::max());  // never clips
}

TEST(ModelFixedVsFloat, ProgrammedCalibrationIsWhatTheRegistersHold) {
  const golden::ImuScale imu;
  const Config c = default_config();
  golden::method1::ImuCalibration cal = golden::method1::configured_calibration(c, imu);
  cal.gyro_bias_radps = {0.0123456789, -0.02, 0.001};
  cal.mag_b_uT = {12.345678, -3.0, 0.5};
  cal.accel_b_mps2 = {0.0123, 0.0, -0.04};
  cal.gyro_scale = {1.0123456789, 0.99, 1.0};
  model::Datapath chip;
  configure_chip(chip, c, imu, cal, ChipMethod::kOdometryImu);
  const auto programmed = programmed_calibration(chip, imu, c.capsule.sample_period_s, cal);
  // Within half a register LSB of what was asked, and programming it again changes nothing.
  const double gyro_reg_lsb = std::ldexp(imu.gyro_radps_per_lsb, -model::fmts::ImuOffset::F);
  const double mag_reg_lsb = std::ldexp(imu.mag_T_per_lsb * 1e6, -model::fmts::MagOffset::F);
  EXPECT_NEAR(programmed.gyro_bias_radps.x(), cal.gyro_bias_radps.x(), 0.5 * gyro_reg_lsb);
  EXPECT_NEAR(programmed.mag_b_uT.x(), cal.mag_b_uT.x(), 0.5 * mag_reg_lsb);
  EXPECT_NE(programmed.gyro_bias_radps.x(), cal.gyro_bias_radps.x());  // it was rounded: the test sees the registers
  EXPECT_NEAR(programmed.gyro_scale.x(), cal.gyro_scale.x(), 1e-6);     // GyroScale: 21 significant bits
  EXPECT_NE(programmed.gyro_scale.x(), cal.gyro_scale.x());
  EXPECT_EQ(programmed.mag_clip_code, golden::method1::mag_clip_code(c, imu));
  model::Datapath again;
  configure_chip(again, c, imu, programmed, ChipMethod::kOdometryImu);
  for (int k = 0; k < model::kRegCount; ++k)
    EXPECT_EQ(again.regs().get(static_cast<model::Reg>(k)), chip.regs().get(static_cast<model::Reg>(k))) << k;
}

}  // namespace
}  // namespace wf::host
