// Golden traces: line_150mm (odometry-imu), l_shape (magnetofuse), corners (directed corner cases and
// seeded random records, FuseEnable = 1 with the AHRS heading).
#include "host/chip_driver/golden_traces.hpp"

#include "golden/common/config/load.hpp"
#include "host/chip_driver/chip_driver.hpp"
#include "host/chip_driver/sim_run.hpp"

#include <random>
#include <sstream>
#include <stdexcept>

namespace wf::host {

using namespace wf::golden;  // this file converts golden run data for the chip

namespace {

/// Samples kept per simulated trace: 10 s at 50 Hz keeps the three traces well under 1 MB.
constexpr std::size_t kTraceSamples = 500;

RunData truncated_run(const std::string& scenario) {
  return simulate_file("golden/scenarios/" + scenario + ".toml", kTraceSamples).run;
}

/// Directed corner cases then seeded random records, straight through the chip.
model::Trace corner_trace() {
  model::Datapath chip;
  chip.write_reg(model::Reg::FuseEnable, 1);
  chip.reset_state();
  model::Trace t;
  t.meta = {{"model", "wcefuse fixed datapath"}, {"method", "corners"}};
  for (int k = 0; k < model::kRegCount; ++k) t.regs[k] = chip.regs().get(static_cast<model::Reg>(k));
  const auto level = [](model::ChipInput& in) {
    in.accel = {0, 0, 16384};
    in.mag = {200, 0, -300};
  };
  std::vector<model::ChipInput> ins;
  for (int k = 0; k < 40; ++k) {  // level and still
    model::ChipInput in;
    level(in);
    ins.push_back(in);
  }
  for (int k = 0; k < 30; ++k) {  // full-scale counts on every camera, both signs
    model::ChipInput in;
    level(in);
    for (auto& c : in.cam) c = {k % 3 == 0 ? -128 : 127, -128, 255};
    ins.push_back(in);
  }
  for (int k = 0; k < 10; ++k) ins.push_back(model::ChipInput{});  // zero accelerometer and magnetometer
  for (int k = 0; k < 10; ++k) {  // magnetometer parallel to gravity (no west)
    model::ChipInput in;
    in.accel = {0, 0, 16384};
    in.mag = {0, 0, -300};
    ins.push_back(in);
  }
  for (int k = 0; k < 5; ++k) {  // full-scale gyro: restart
    model::ChipInput in;
    level(in);
    in.gyro = {32767, -32768, 32767};
    ins.push_back(in);
  }
  for (int k = 0; k < 10; ++k) {  // host fixes, one with a zero moment, positions at the format's edges
    model::ChipInput in;
    level(in);
    in.cam[0] = {50, 0, 10};
    in.fix_valid = 1;
    in.fix_pos = {k % 2 ? 2147483647 : -2147483647 - 1, 1 << 26, -(1 << 27)};
    in.fix_moment = k == 3 ? std::array<std::int64_t, 3>{0, 0, 0} : std::array<std::int64_t, 3>{1 << 30, -(1 << 29), 7};
    ins.push_back(in);
  }
  std::mt19937_64 rng(20261213);  // raw 64-bit draws only: portable across standard libraries
  const auto draw = [&rng](int bits) {
    return static_cast<std::int64_t>(rng() >> (64 - bits)) - (std::int64_t{1} << (bits - 1));
  };
  for (int k = 0; k < 200; ++k) {  // random records
    model::ChipInput in;
    for (int i = 0; i < 3; ++i) {
      in.accel[static_cast<std::size_t>(i)] = draw(16);
      in.gyro[static_cast<std::size_t>(i)] = draw(12);
      in.mag[static_cast<std::size_t>(i)] = draw(16);
    }
    for (auto& c : in.cam) c = {draw(8), draw(8), draw(8) + 128};
    in.fix_valid = (rng() >> 63) != 0 ? 1 : 0;
    for (int i = 0; i < 3; ++i) {
      in.fix_pos[static_cast<std::size_t>(i)] = draw(28);
      in.fix_moment[static_cast<std::size_t>(i)] = draw(31);
    }
    ins.push_back(in);
  }
  for (const auto& in : ins) t.records.push_back({in, chip.step(in)});
  return t;
}

}  // namespace

std::vector<std::string> golden_trace_names() { return {"line_150mm", "l_shape", "corners"}; }

model::Trace make_golden_trace(const std::string& name) {
  if (name == "corners") return corner_trace();
  const Config config = default_config();
  if (name == "line_150mm") {
    FixedRun fx = run_fixed(truncated_run(name), config, ChipMethod::kOdometryImu);
    fx.trace.meta.emplace_back("scenario", name + " (first 500 samples)");
    return fx.trace;
  }
  if (name == "l_shape") {
    FixedRun fx = run_fixed(truncated_run(name), config, ChipMethod::kMagnetOFuse);
    fx.trace.meta.emplace_back("scenario", name + " (first 500 samples)");
    return fx.trace;
  }
  throw std::invalid_argument("no golden trace '" + name + "'");
}

std::string golden_trace_csv(const std::string& name) {
  std::ostringstream os;
  model::write_trace_csv(os, make_golden_trace(name));
  return os.str();
}

}  // namespace wf::host
