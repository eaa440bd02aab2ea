// Golden-trace regression: every scenario of golden/scenarios/ is simulated, the chip driver makes its
// trace for every method the chip runs (Method 2 only when the capsule carries the magnet), and the RTL
// is co-simulated against the trace's recorded model outputs: 0 mismatches on every field of every
// sample. Prints samples and clock cycles compared. exam_8h (1.44 M samples) runs only in the slow
// binary (test_cosim_scenarios_slow, odometry-imu: Method 2's float solver over 8 h is a study of its
// own, docs/precision.md); the cosim binary runs all the others.
#include <gtest/gtest.h>

#include "golden/common/config/load.hpp"
#include "host/chip_driver/chip_driver.hpp"
#include "host/chip_driver/sim_run.hpp"
#include "tb/cosim/stimulus.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

/// The long exam: only under label slow.
constexpr const char* kLongExam = "exam_8h";

#ifdef WF_COSIM_SCENARIOS_SLOW
constexpr bool kSlow = true;
#else
constexpr bool kSlow = false;
#endif

/// Scenario names of golden/scenarios/ this binary runs (sorted).
std::vector<std::string> scenarios() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator("golden/scenarios")) {
    if (e.path().extension() != ".toml") continue;
    const std::string name = e.path().stem().string();
    if ((name == kLongExam) == kSlow) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(CosimScenarios, EveryScenarioEveryMethodBitExact) {
  const wf::golden::Config config = wf::golden::default_config();
  wf::tb::LockstepOptions opt;
  opt.fst_path = (std::filesystem::temp_directory_path() / "wf_cosim_scenario_mismatch.fst").string();
  std::size_t samples = 0;
  std::uint64_t cycles = 0;
  std::size_t runs = 0;
  std::size_t mismatches = 0;
  const std::vector<std::string> names = scenarios();
  ASSERT_FALSE(names.empty());
  for (const std::string& name : names) {
    const wf::host::SimulatedRun sim = wf::host::simulate_file("golden/scenarios/" + name + ".toml");
    std::vector<wf::host::ChipMethod> methods = {wf::host::ChipMethod::kOdometryImu};
    if (sim.has_magnet && !kSlow) {
      methods.push_back(wf::host::ChipMethod::kOdometryMag);
      methods.push_back(wf::host::ChipMethod::kMagnetOFuse);
    }
    for (const wf::host::ChipMethod m : methods) {
      const wf::model::Trace trace = wf::host::run_fixed(sim.run, config, m).trace;
      const wf::tb::LockstepReport r = wf::tb::cosim_trace(trace, wf::tb::TraceReference::kTrace, opt);
      std::printf("[%s %s] samples %zu, cycles %llu, mismatches %zu, %.0f samples/s\n", name.c_str(),
                  wf::host::method_name(m).c_str(), r.samples, static_cast<unsigned long long>(r.cycles),
                  r.mismatches, r.samples_per_second());
      EXPECT_EQ(r.samples, trace.records.size()) << name << " " << wf::host::method_name(m);
      EXPECT_EQ(r.mismatches, 0u) << name << " " << wf::host::method_name(m) << ": " << r.first->describe();
      mismatches += r.mismatches;
      samples += r.samples;
      cycles += r.cycles;
      ++runs;
    }
  }
  std::printf("co-simulated %zu scenario runs: %zu samples, %llu cycles, %zu mismatches\n", runs, samples,
              static_cast<unsigned long long>(cycles), mismatches);
}

}  // namespace
