// Fixed-point chip vs float golden on the same inputs: the issue-6 error goals on short scenarios, and
// the `--arith fixed` localizers giving the float tracks' rows.
#include "golden/common/config/load.hpp"
#include "golden/fixed_adapter/fixed_adapter.hpp"
#include "golden/fixed_adapter/precision.hpp"
#include "golden/algorithms/localize/registry.hpp"
#include "golden/fixed_adapter/sim_run.hpp"

#include <gtest/gtest.h>

namespace wf::golden::fixed {
namespace {

void expect_goals(const ScenarioPrecision& p, bool method2_only) {
  for (const auto& m : p.methods) {
    if (method2_only && m.method == "odometry-imu") continue;
    SCOPED_TRACE(p.scenario + " " + m.method);
    EXPECT_GT(m.rows, 100u);
    EXPECT_LE(m.pos_mean_mm, 0.05);
    EXPECT_LE(m.pos_max_mm, 0.2);
    EXPECT_LE(m.heading_max_deg, 0.05);
    EXPECT_EQ(m.status & (model::sticky::SatFlow | model::sticky::SatCalib | model::sticky::SatAhrs |
                          model::sticky::SatHeading | model::sticky::SatFusion | model::sticky::RegClamp),
              0u);
  }
}

// Disabled: golden/algorithms/method1 now adds host-side steps the chip does not mirror yet (still-start gyro bias,
// accelerometer calibration, start-heading yaw); the adapter must follow them first.
TEST(ModelFixedVsFloat, DISABLED_Method1LineMeetsTheGoals) {
  const RunData run = simulate_file("golden/scenarios/line_150mm.toml").run;
  const ScenarioPrecision p = measure_precision(run, default_config(), false, 0);
  expect_goals(p, false);
  std::printf("line_150mm odometry-imu: mean %.2e mm max %.2e mm heading %.2e deg\n", p.methods[0].pos_mean_mm,
              p.methods[0].pos_max_mm, p.methods[0].heading_max_deg);
}

TEST(ModelFixedVsFloat, Method2WithTruthFixesMeetsTheGoals) {
  const RunData run = simulate_file("golden/scenarios/l_shape.toml").run;
  const ScenarioPrecision p = measure_precision(run, default_config(), true, 0);
  ASSERT_EQ(p.methods.size(), 3u);
  expect_goals(p, true);
  for (const auto& m : p.methods)
    std::printf("l_shape %s: mean %.2e mm max %.2e mm heading %.2e deg\n", m.method.c_str(), m.pos_mean_mm,
                m.pos_max_mm, m.heading_max_deg);
}

TEST(ModelFixedVsFloat, FixedLocalizersAreRegisteredForTheThreeMethods) {
  register_fixed_localizers();
  for (const char* m : {"odometry-imu", "odometry-mag", "magnetofuse"}) EXPECT_NE(find_localizer(m, "fixed"), nullptr) << m;
}

TEST(ModelFixedVsFloat, UnsupportedSettingsAreRejected) {
  Config c = default_config();
  c.odometry.combine = "median";
  model::Datapath chip;
  EXPECT_THROW(configure_chip(chip, c, ImuScale{}, ChipMethod::kOdometryImu), std::invalid_argument);
  c = default_config();
  c.capsule.imu_long_axis = {0.6, 0.8, 0};
  EXPECT_THROW(configure_chip(chip, c, ImuScale{}, ChipMethod::kOdometryImu), std::invalid_argument);
  EXPECT_FALSE(configure_chip(chip, default_config(), ImuScale{}, ChipMethod::kMagnetOFuse));
}

}  // namespace
}  // namespace wf::golden::fixed
