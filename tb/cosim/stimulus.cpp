// Stimulus generation for co-simulation and the model as reference.
#include "tb/cosim/stimulus.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <random>

namespace wf::tb {

namespace {

using Rng = std::mt19937_64;

/// Uniform integer in [lo, hi].
std::int64_t uni(Rng& rng, std::int64_t lo, std::int64_t hi) {
  return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
}

/// True with probability p.
bool chance(Rng& rng, double p) { return std::bernoulli_distribution(p)(rng); }

/// Clamps to int16 (the IMU's raw code range).
std::int64_t imu(double v) { return std::clamp<std::int64_t>(std::llround(v), -32768, 32767); }

/// A random legal-or-not raw value for register `addr`: mostly in range, sometimes beyond it.
std::int64_t random_reg_value(Rng& rng, int addr) {
  const auto r = static_cast<model::Reg>(addr);
  const std::int64_t lo = model::RegisterFile::lo_raw(r);
  const std::int64_t hi = model::RegisterFile::hi_raw(r);
  const std::int64_t bus_lo = INT32_MIN;
  const std::int64_t bus_hi = INT32_MAX;
  if (chance(rng, 0.1)) return uni(rng, bus_lo, bus_hi);  // anything the 32-bit bus can carry
  return uni(rng, std::max(lo, bus_lo), std::min(hi, bus_hi));
}

/// Settings that keep the datapath in its working range while registers are randomized.
std::vector<std::pair<model::Reg, double>> sane_settings() {
  return {{model::Reg::FuseEnable, 1.0}, {model::Reg::DirSource, 0.0}};
}

}  // namespace

Stimulus random_stimulus(std::uint64_t seed, std::size_t samples) {
  Rng rng(seed);
  Stimulus s;
  s.inputs.reserve(samples);
  // A capsule turning slowly: gravity and the earth field rotate in the sensor frame.
  double yaw = 0.0, pitch = 0.0;
  for (const auto& [reg, value] : sane_settings()) {
    s.writes.push_back({0, static_cast<int>(reg), static_cast<std::int64_t>(value)});
  }
  for (std::size_t k = 0; k < samples; ++k) {
    model::ChipInput in;
    yaw += std::normal_distribution<double>(0.0, 0.02)(rng);
    pitch += std::normal_distribution<double>(0.0, 0.01)(rng);
    const double g = 16384.0, m = 300.0;
    const double ax = -std::sin(pitch) * g, ay = std::cos(pitch) * std::sin(yaw) * 0.1 * g,
                 az = std::cos(pitch) * g;
    const double mx = m * std::cos(yaw), my = -m * std::sin(yaw), mz = 0.6 * m;
    in.accel = {imu(ax + uni(rng, -300, 300)), imu(ay + uni(rng, -300, 300)), imu(az + uni(rng, -300, 300))};
    in.gyro = {uni(rng, -400, 400), uni(rng, -400, 400), uni(rng, -400, 400)};
    in.mag = {imu(mx + uni(rng, -20, 20)), imu(my + uni(rng, -20, 20)), imu(mz + uni(rng, -20, 20))};
    // Occasional extremes: full-scale or zero sensors.
    if (chance(rng, 0.002)) in.gyro[static_cast<std::size_t>(uni(rng, 0, 2))] = chance(rng, 0.5) ? 32767 : -32768;
    if (chance(rng, 0.002)) in.accel = {0, 0, 0};
    if (chance(rng, 0.002)) in.mag = {0, 0, 0};
    if (chance(rng, 0.001)) in.accel = {uni(rng, -32768, 32767), uni(rng, -32768, 32767), uni(rng, -32768, 32767)};
    if (chance(rng, 0.001)) in.mag = in.accel;  // magnetometer parallel to gravity
    for (auto& c : in.cam) {
      c.dx = chance(rng, 0.05) ? (chance(rng, 0.5) ? 127 : -128) : uni(rng, -20, 20);
      c.dy = uni(rng, -128, 127);
      c.squal = chance(rng, 0.2) ? 0 : uni(rng, 0, 255);
    }
    if (chance(rng, 0.1)) {
      in.fix_valid = 1;
      for (int i = 0; i < 3; ++i) {
        in.fix_pos[static_cast<std::size_t>(i)] = uni(rng, -(std::int64_t{1} << 28), std::int64_t{1} << 28);
        in.fix_moment[static_cast<std::size_t>(i)] = uni(rng, -(std::int64_t{1} << 30), std::int64_t{1} << 30);
      }
      if (chance(rng, 0.02)) in.fix_moment = {0, 0, 0};
      if (chance(rng, 0.01)) in.fix_moment = {1, 0, 0};  // smallest non-zero moment
    }
    s.inputs.push_back(in);
    // Register writes between samples.
    if (k > 0 && chance(rng, 0.004)) {
      const double pick = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      if (pick < 0.1) {
        s.writes.push_back({k, kStatusAddr, 0});
      } else if (pick < 0.15) {
        s.writes.push_back({k, kCtrlAddr, 0});
      } else {
        const int addr = static_cast<int>(uni(rng, 0, model::kRegCount - 1));
        s.writes.push_back({k, addr, random_reg_value(rng, addr)});
      }
    }
  }
  return s;
}

Stimulus corner_stimulus() {
  Stimulus s;
  auto add = [&s](const model::ChipInput& in, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) s.inputs.push_back(in);
  };
  auto reg = [&s](model::Reg r, std::int64_t raw) {
    s.writes.push_back({s.inputs.size(), static_cast<int>(r), raw});
  };
  model::ChipInput rest;
  rest.accel = {0, 0, 16384};
  rest.mag = {300, 0, 200};
  // Full-scale counts every sample, all cameras in contact, both signs.
  model::ChipInput fwd = rest;
  for (auto& c : fwd.cam) c = {127, 127, 255};
  add(fwd, 40);
  model::ChipInput back = rest;
  for (auto& c : back.cam) c = {-128, -128, 255};
  add(back, 40);
  // Zero accelerometer, zero magnetometer, both zero, magnetometer parallel to gravity.
  model::ChipInput z = rest;
  z.accel = {0, 0, 0};
  add(z, 10);
  z = rest;
  z.mag = {0, 0, 0};
  add(z, 10);
  z.accel = {0, 0, 0};
  add(z, 10);
  z = rest;
  z.mag = {0, 0, 5000};
  add(z, 10);
  // Full-scale and over-range gyroscope (restart), then recovery.
  model::ChipInput spin = rest;
  spin.gyro = {32767, -32768, 32767};
  add(spin, 30);
  add(rest, 30);
  // Extreme accelerometer (rejection and recovery).
  model::ChipInput shake = rest;
  shake.accel = {32767, -32768, 0};
  add(shake, 300);
  // Host fixes: zero moment, tiny moment, full-scale moment and position, with fusion on.
  reg(model::Reg::FuseEnable, 1);
  model::ChipInput fix = fwd;
  fix.fix_valid = 1;
  fix.fix_pos = {INT32_MAX, INT32_MIN, 0};
  fix.fix_moment = {0, 0, 0};
  add(fix, 3);
  fix.fix_moment = {1, 0, 0};
  add(fix, 3);
  fix.fix_moment = {INT32_MAX, INT32_MIN, INT32_MAX};
  add(fix, 3);
  reg(model::Reg::DirSource, 1);
  add(fix, 5);
  add(fwd, 20);
  // Saturating accumulators: the largest camera scale and start positions at the edge.
  reg(model::Reg::DxCoefR, INT32_MAX);
  reg(model::Reg::StartX, INT32_MAX);
  reg(model::Reg::StartY, INT32_MIN);
  s.writes.push_back({s.inputs.size(), kCtrlAddr, 0});
  add(fwd, 200);
  add(back, 50);
  // Out-of-range register writes, status clear mid-stream, axis and mask changes.
  reg(model::Reg::HeadingAxis, 7);
  reg(model::Reg::CamMask, -1);
  reg(model::Reg::AlphaMax, INT32_MAX);
  add(fwd, 5);
  s.writes.push_back({s.inputs.size(), kStatusAddr, 0});
  add(fwd, 5);
  reg(model::Reg::HeadingAxis, 1);
  reg(model::Reg::Gain, 0);
  add(rest, 10);
  reg(model::Reg::RecoveryPeriod, 0);
  add(shake, 10);
  return s;
}

std::vector<RegWrite> trace_writes(const model::Trace& trace) { return trace_writes(trace.regs); }

std::vector<RegWrite> trace_writes(const std::array<std::int64_t, model::kRegCount>& regs) {
  std::vector<RegWrite> w;
  for (int k = 0; k < model::kRegCount; ++k) w.push_back({0, k, regs[static_cast<std::size_t>(k)]});
  w.push_back({0, kCtrlAddr, 0});     // state reset with the loaded settings (start position, gains)
  w.push_back({0, kStatusAddr, 0});   // loading registers is not part of the run's status
  return w;
}

Reference recorded_reference(std::function<model::ChipOutput(std::size_t)> out_at) {
  auto next = std::make_shared<std::size_t>(0);
  Reference r;
  r.reset = [next] { *next = 0; };
  r.write = [](int, std::int64_t) {};
  r.step = [next, out_at = std::move(out_at)](const model::ChipInput&) { return out_at((*next)++); };
  return r;
}

Reference model_reference(model::Datapath& dp) {
  Reference r;
  r.reset = [&dp] { dp = model::Datapath(); };
  r.write = [&dp](int addr, std::int64_t raw) {
    if (addr < model::kRegCount) {
      dp.write_reg(static_cast<model::Reg>(addr), raw);
    } else if (addr == kStatusAddr) {
      dp.clear_status();
    } else if (addr == kCtrlAddr) {
      dp.reset_state();
    }
  };
  r.step = [&dp](const model::ChipInput& in) { return dp.step(in); };
  return r;
}

}  // namespace wf::tb

namespace wf::tb {

LockstepReport cosim_trace(const model::Trace& trace, TraceReference reference, const LockstepOptions& options) {
  std::vector<model::ChipInput> inputs;
  inputs.reserve(trace.records.size());
  for (const auto& r : trace.records) inputs.push_back(r.in);
  const std::vector<RegWrite> writes = trace_writes(trace);
  model::Datapath dp;
  if (reference == TraceReference::kModel) return run_lockstep(inputs, writes, model_reference(dp), options);
  return run_lockstep(inputs, writes, recorded_reference([&trace](std::size_t k) { return trace.records[k].out; }),
                      options);
}

LockstepReport cosim_stream(RecordPipe& pipe, TraceReference reference, const LockstepOptions& options) {
  const std::optional<RecordPipe::Regs> regs = pipe.regs();
  if (!regs) return {};
  std::vector<model::ChipInput> inputs;
  std::vector<model::ChipOutput> recorded_out;
  const InputSource next = [&](std::size_t k) -> const model::ChipInput* {
    while (inputs.size() <= k) {
      model::ChipRecord rec;
      if (!pipe.pop(rec)) return nullptr;
      inputs.push_back(rec.in);
      if (reference == TraceReference::kTrace) recorded_out.push_back(rec.out);
    }
    return &inputs[k];
  };
  model::Datapath dp;
  const Reference ref = reference == TraceReference::kModel
                            ? model_reference(dp)
                            : recorded_reference([&recorded_out](std::size_t k) { return recorded_out[k]; });
  const LockstepReport r = run_lockstep_from(next, inputs, trace_writes(*regs), ref, options);
  pipe.cancel();  // a run stopped at a mismatch wants no more records
  return r;
}

}  // namespace wf::tb
