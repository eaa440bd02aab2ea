// Throughput of the whole fixed-point datapath (calibration, AHRS, heading, flow, fusion) against the
// float golden datapath (hardware AHRS, heading, camera mean, odometry) on the same capsule samples.
// Prints the fixed/float ratio measured in the same run.
#include "golden/common/config/load.hpp"
#include "host/chip_driver/chip_driver.hpp"
#include "golden/algorithms/method1/hardware_ahrs.hpp"
#include "golden/algorithms/method1/heading.hpp"
#include "golden/algorithms/method1/method1.hpp"
#include "golden/algorithms/method1/odometry.hpp"
#include "host/chip_driver/sim_run.hpp"
#include "tests/bench/rate_reporter.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>

namespace {

using namespace wf::golden;

const RunData& bench_run() {
  static const RunData run = wf::host::simulate_file("golden/scenarios/l_shape.toml").run;
  return run;
}

void BM_FixedDatapath(benchmark::State& state) {
  const RunData& run = bench_run();
  std::vector<wf::model::ChipInput> ins;
  for (const auto& s : run.capsule) ins.push_back(wf::host::chip_input(s));
  wf::model::Datapath chip;
  const Config config = default_config();
  wf::host::configure_chip(chip, config, run.imu_scale, method1::configured_calibration(config, run.imu_scale),
                           wf::host::ChipMethod::kOdometryImu);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(chip.step(ins[k]));
    if (++k == ins.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_FloatDatapath(benchmark::State& state) {
  const RunData& run = bench_run();
  const Config config = default_config();
  const ImuScale& sc = run.imu_scale;
  method1::HardwareAhrs ahrs;
  method1::Odometry odo(Vec3::Zero());
  const double m_per_count = method1::metres_per_count(config);
  std::size_t k = 0;
  for (auto _ : state) {
    const CapsuleSample& s = run.capsule[k];
    const Vec3 g = Vec3(s.gyro[0], s.gyro[1], s.gyro[2]) * sc.gyro_radps_per_lsb;
    const Vec3 a = Vec3(s.accel[0], s.accel[1], s.accel[2]) * sc.accel_mps2_per_lsb;
    const Vec3 m = Vec3(s.mag[0], s.mag[1], s.mag[2]) * sc.mag_T_per_lsb;
    ahrs.update(g, a, m, 0.02);
    const Vec3 h = method1::heading_from_quaternion(ahrs.quaternion(), Vec3::UnitX());
    const auto d = method1::combine_cameras(s.cameras, config.odometry, m_per_count);
    odo.step(d.d_mx_m, h);
    benchmark::DoNotOptimize(odo.position());
    if (++k == run.capsule.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_FixedDatapath);
BENCHMARK(BM_FloatDatapath);


}  // namespace

int main(int argc, char** argv) {
  const std::array<const char*, 2> names{"BM_FixedDatapath", "BM_FloatDatapath"};
  return wf::bench::run_and_report_rates(argc, argv, names, [](const std::array<double, 2>& r) {
    std::printf("fixed datapath %.2f M samples/s, float %.2f M samples/s, fixed/float = %.2f\n", r[0] / 1e6,
                r[1] / 1e6, r[0] / r[1]);
  });
}
