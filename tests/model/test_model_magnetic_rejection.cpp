// The AHRS's magnetic rejection on a local disturbance (docs/method1.md, "Magnetic disturbances along the
// path"): the object of line_600mm_disturbed turns the field by up to 27 deg near mid-path, so the
// west-residual rejection must fire there, in the float golden (HardwareAhrs state) and in the fixed chip
// (its live MagIgnored / MagRecovery flags), and without the object only on isolated noisy samples.
#include "golden/algorithms/localize/registry.hpp"
#include "golden/algorithms/method1/method1.hpp"
#include "golden/algorithms/method1/register.hpp"
#include "golden/common/config/load.hpp"
#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"
#include "host/chip_driver/chip_driver.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace wf::host {
namespace {

namespace method1 = golden::method1;

/// line_600mm_disturbed cut to 0.15 ... 0.45 m around the object at 0.30 m (2 s still, then 30 s at
/// 1 cm/s), with a magnetometer free of iron so the default (identity) calibration is exact.
golden::Scenario short_run(bool with_object) {
  golden::Scenario sc = golden::load_scenario("golden/scenarios/line_600mm_disturbed.toml");
  sc.capsule.start_arc_m = 0.15;
  sc.motion.at(1).distance_m = 0.30;
  sc.info.duration_s = 33.0;
  sc.imu.mag_hard_iron_rms_T = 0.0;
  sc.imu.mag_soft_iron_rms = 0.0;
  if (!with_object) sc.ambient.disturbances.clear();
  return sc;
}

struct Counts {
  method1::MagneticRejectionCount float_count;
  method1::MagneticRejectionCount fixed_count;
};

Counts counts_of(const golden::RunData& run) {
  const golden::Config config = golden::default_config();
  Counts c;
  c.float_count = method1::count_magnetic_rejection(method1::run_method1(run, config, method1::AhrsKind::kHardware));
  c.fixed_count = magnetic_rejection_count(run_fixed_method1(run, config).trace);
  return c;
}

TEST(MagneticRejection, FiresOnTheDisturbedLineInFloatAndInTheChip) {
  const golden::RunData run = golden::simulate(short_run(true));
  const Counts c = counts_of(run);
  for (const auto* count : {&c.float_count, &c.fixed_count}) {
    SCOPED_TRACE(count == &c.float_count ? "float" : "fixed");
    EXPECT_EQ(count->samples, run.capsule.size());
    EXPECT_GT(count->ignored, 50U);  // more than a second of the field set aside
    EXPECT_GE(count->episodes, 1U);
    std::printf("%s\n", method1::describe_magnetic_rejection(*count, 0.02).c_str());
  }
  // The chip follows the golden within a few samples (the flags come from residuals that differ in the LSBs).
  EXPECT_NEAR(static_cast<double>(c.fixed_count.ignored), static_cast<double>(c.float_count.ignored), 5.0);
  EXPECT_NEAR(static_cast<double>(c.fixed_count.recovered), static_cast<double>(c.float_count.recovered), 5.0);
}

TEST(MagneticRejection, FiresOnlyOnIsolatedNoisySamplesWithoutTheObject) {
  // The default angle (5 deg) is 3.5 times the noise of one sample's west direction: the magnetometer's
  // noise alone trips it now and then, on single samples, never for long enough to force a recovery.
  const Counts c = counts_of(golden::simulate(short_run(false)));
  for (const auto* count : {&c.float_count, &c.fixed_count}) {
    SCOPED_TRACE(count == &c.float_count ? "float" : "fixed");
    EXPECT_LE(count->ignored, 5U);
    EXPECT_EQ(count->ignored, count->episodes);  // each one alone
    EXPECT_EQ(count->recovered, 0U);
  }
}

TEST(MagneticRejection, LocalizeReportsTheCountInFloatAndFixed) {
  golden::register_method1_localizers();
  register_fixed_localizers();
  const golden::RunData run = golden::simulate(short_run(true));
  for (const char* arith : {"float", "fixed"}) {
    SCOPED_TRACE(arith);
    const golden::LocalizerEntry* e = golden::find_localizer("odometry-imu", arith);
    ASSERT_NE(e, nullptr);
    std::vector<std::string> notes;
    golden::LocalizeOptions options;
    options.notes = &notes;
    (void)e->fn(run, golden::default_config(), options);
    ASSERT_EQ(notes.size(), 1U);
    EXPECT_NE(notes[0].find("AHRS magnetic rejection: magnetometer ignored in"), std::string::npos) << notes[0];
  }
}

}  // namespace
}  // namespace wf::host
