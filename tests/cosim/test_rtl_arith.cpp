// `--arith rtl` against `--arith fixed`: the chip driver runs each method once on the fixed-point model
// and once on the verilated RTL (tb/cosim/rtl_host_chip.hpp); the tracks must be identical row for row
// (time, position, heading, alpha bit for bit), and so must every output record, status included (the
// host converts every real value to raw words for both chips, host/chip_driver/chip.hpp).
#include <gtest/gtest.h>

#include "golden/common/config/load.hpp"
#include "host/chip_driver/chip_driver.hpp"
#include "host/chip_driver/sim_run.hpp"
#include "model/formats/formats.hpp"
#include "tb/cosim/rtl_host_chip.hpp"

#include <cmath>
#include <cstdint>

namespace {

/// A short run with the magnet, so that all three methods apply (Method 2 needs the host fixes).
constexpr const char* kScenario = "golden/scenarios/speed_70mm_s.toml";
/// Samples kept: enough for fixes, fusion and the AHRS start-up ramp, cheap in CI.
constexpr std::size_t kSamples = 600;

/// Same double, bit for bit (NaN alphas of the odometry methods compare equal).
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

class RtlArith : public ::testing::TestWithParam<wf::host::ChipMethod> {};

TEST_P(RtlArith, TrackIdenticalToFixed) {
  static const wf::host::SimulatedRun sim = wf::host::simulate_file(kScenario, kSamples);
  ASSERT_TRUE(sim.has_magnet);
  const wf::golden::Config config = wf::golden::default_config();
  const wf::host::ChipMethod m = GetParam();
  const wf::host::FixedRun fixed = wf::host::run_fixed(sim.run, config, m);
  const wf::host::FixedRun rtl = wf::host::run_fixed(sim.run, config, m, wf::tb::rtl_chip_maker());
  ASSERT_FALSE(fixed.track.empty());
  ASSERT_EQ(rtl.track.size(), fixed.track.size());
  for (std::size_t i = 0; i < fixed.track.size(); ++i) {
    const auto& f = fixed.track[i];
    const auto& r = rtl.track[i];
    ASSERT_TRUE(same(r.t_s, f.t_s) && same(r.alpha, f.alpha)) << "row " << i;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(same(r.p_m[k], f.p_m[k]) && same(r.heading[k], f.heading[k])) << "row " << i << " axis " << k;
    }
  }
  ASSERT_EQ(rtl.trace.records.size(), fixed.trace.records.size());
  for (std::size_t i = 0; i < fixed.trace.records.size(); ++i) {
    const wf::model::ChipRecord fr{{}, fixed.trace.records[i].out};
    const wf::model::ChipRecord rr{{}, rtl.trace.records[i].out};
    ASSERT_EQ(wf::model::flatten(rr), wf::model::flatten(fr)) << "record " << i;
  }
  std::printf("[%s] %zu track rows, %zu records identical\n", wf::host::method_name(m).c_str(), fixed.track.size(),
              fixed.trace.records.size());
}

INSTANTIATE_TEST_SUITE_P(EveryChipMethod, RtlArith,
                         ::testing::Values(wf::host::ChipMethod::kOdometryImu, wf::host::ChipMethod::kOdometryMag,
                                           wf::host::ChipMethod::kMagnetOFuse),
                         [](const ::testing::TestParamInfo<wf::host::ChipMethod>& p) {
                           std::string n = wf::host::method_name(p.param);
                           for (char& c : n) if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
