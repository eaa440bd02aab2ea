// The system model with zero fix latency and a lossless RF link gives, row for row and bit for bit, the
// track `wcefuse localize RUN --method magnetofuse --arith rtl` writes for the same run directory
// (`--arith fixed` in a build without Verilator; the two are proven identical by test_rtl_arith).
// The run goes through the files as `wcefuse system` does: simulated world -> run directory -> read
// back -> system model; the reference is the registered localizer on the same read-back run.
#include <gtest/gtest.h>

#include "golden/algorithms/localize/registry.hpp"
#include "golden/common/config/load.hpp"
#include "golden/common/io/run_dir.hpp"
#include "host/chip_driver/chip_driver.hpp"
#include "host/system/system_model.hpp"
#include "host/system/world.hpp"
#if WF_TEST_RTL
#include "tb/cosim/rtl_host_chip.hpp"
#endif

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace {

/// A short Method 2 run (magnet, fixes every 100 ms, fusion moving); its link loses nothing anyway.
constexpr const char* kScenario = "golden/scenarios/speed_70mm_s.toml";

/// Same double, bit for bit (NaN compares equal to NaN).
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(SystemModel, ZeroLatencyLosslessEqualsLocalize) {
  const wf::golden::Config config = wf::golden::default_config();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("wf_test_system_model_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  wf::golden::io::write_run_directory(dir, wf::host::simulate_world(kScenario, std::nullopt, true));
  wf::golden::io::ReadOptions read;
  read.sample_period_s = config.belt.sample_period_s;
  const wf::golden::RunData run = wf::golden::io::read_run_directory(dir, read);

  wf::host::SystemSettings s;
  s.fix_latency_s = 0.0;
  s.method = wf::host::ChipMethod::kMagnetOFuse;
#if WF_TEST_RTL
  const wf::host::ChipMaker chip = wf::tb::rtl_chip_maker();
  const char* arith = "rtl";
  wf::tb::register_rtl_localizers();
#else
  const wf::host::ChipMaker chip;
  const char* arith = "fixed";
  wf::host::register_fixed_localizers();
#endif
  const wf::host::SystemResult sys = wf::host::run_system(run, config, s, chip);
  const auto* entry = wf::golden::find_localizer("magnetofuse", arith);
  ASSERT_NE(entry, nullptr);
  wf::golden::LocalizeOptions options;
  options.quiet = true;
  const std::vector<wf::golden::TrackSample> ref = entry->fn(run, config, options);

  EXPECT_EQ(sys.frames_lost, 0U);
  EXPECT_EQ(sys.frames_sent, run.capsule.size());
  EXPECT_GT(sys.fixes, 0U);
  EXPECT_EQ(sys.fixes_delivered, sys.fixes);
  EXPECT_EQ(sys.mean_fix_delay_s, 0.0);
  ASSERT_FALSE(ref.empty());
  ASSERT_EQ(sys.track.size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const auto& a = sys.track[i];
    const auto& b = ref[i];
    ASSERT_TRUE(same(a.t_s, b.t_s) && same(a.alpha, b.alpha)) << "row " << i;
    for (int k = 0; k < 3; ++k)
      ASSERT_TRUE(same(a.p_m[k], b.p_m[k]) && same(a.heading[k], b.heading[k])) << "row " << i << " axis " << k;
  }
  std::printf("system (%s chip, 0 ms, lossless): %zu rows identical to localize --arith %s; %zu fixes\n", arith,
              ref.size(), arith, sys.fixes);
  std::filesystem::remove_all(dir);
}

}  // namespace
