// Model-driven vector scripts and the corner set (host/vectors/model_script.hpp).
#include "host/vectors/model_script.hpp"

#include "model/datapath/datapath.hpp"
#include "model/formats/formats.hpp"

#include <algorithm>
#include <limits>

namespace wf::host {

namespace {

/// Status register address on the bus (a write clears the sticky status).
constexpr int kStatusAddr = model::kRegCount;
/// CTRL address (a write resets the block states).
constexpr int kCtrlAddr = model::kRegCount + 1;
/// Samples of the corner set's register-extremes segments (each: all registers at one end of their range).
constexpr int kExtremeSamples = 8;
/// Recovery period of the corner set's rejection segment, samples: both sensors are rejected for longer.
constexpr std::int64_t kCornerRecoveryPeriod = 2;
/// Samples of the rejection segment: the start-up sample, then several recovery periods.
constexpr int kRejectionSamples = 12;
/// 1 g on one accelerometer axis at the MPU-9250's +-2 g range, LSB.
constexpr std::int16_t kOneG = 16384;
/// A magnetometer reading of the segment, LSB (about 3 times the geomagnetic field).
constexpr std::int16_t kMagReading = 20000;

/// The rejection segment: gain ramp of one sample, a zero rejection threshold and a short recovery period,
/// under a gravity and a field both 45 degrees away from what the level start attitude expects. Every
/// sample's feedback is rejected until the recovery trigger forces each sensor back (AccRecovery,
/// MagRecovery: the live flags the golden traces never reach, since their sensors agree with the attitude).
void append_rejection_segment(ModelStream& s) {
  const std::size_t at = s.inputs.size();
  const model::Datapath reset_state;
  for (int k = 0; k < model::kRegCount; ++k) s.writes.push_back({at, k, reset_state.regs().get(static_cast<model::Reg>(k))});
  s.writes.push_back({at, static_cast<int>(model::Reg::GainStep), model::RegisterFile::hi_raw(model::Reg::GainStep)});
  s.writes.push_back({at, static_cast<int>(model::Reg::AccReject), 0});
  s.writes.push_back({at, static_cast<int>(model::Reg::MagReject), 0});
  s.writes.push_back({at, static_cast<int>(model::Reg::RecoveryPeriod), kCornerRecoveryPeriod});
  s.writes.push_back({at, kCtrlAddr, 0});  // the AHRS starts again: one ramp sample, then rejection
  model::ChipInput in;
  in.accel = {kOneG, 0, kOneG};
  in.mag = {kMagReading, kMagReading, -kMagReading};
  for (int i = 0; i < kRejectionSamples; ++i) s.inputs.push_back(in);
}

}  // namespace

std::vector<VectorStep> model_script(const ModelStream& stream, ScriptReach* reach) {
  std::vector<VectorStep> script;
  model::Datapath dp;
  std::vector<bool> clamped(static_cast<std::size_t>(model::kRegCount), false);
  ScriptReach r;
  std::size_t w = 0;
  std::size_t pr = 0;
  for (std::size_t i = 0; i <= stream.inputs.size(); ++i) {
    while (pr < stream.pin_resets.size() && stream.pin_resets[pr] == i) {
      VectorStep st;
      st.kind = VectorStep::Kind::kPinReset;
      script.push_back(st);
      dp = model::Datapath();
      ++r.pin_resets;
      ++pr;
    }
    while (w < stream.writes.size() && stream.writes[w].before_sample == i) {
      const StreamWrite& x = stream.writes[w++];
      VectorStep st;
      st.kind = VectorStep::Kind::kWriteReg;
      st.addr = x.addr;
      st.raw = x.raw;
      st.refused = x.addr < 0 || x.addr > kCtrlAddr;
      script.push_back(st);
      if (x.addr >= 0 && x.addr < model::kRegCount) {
        const auto reg = static_cast<model::Reg>(x.addr);
        if (dp.write_reg(reg, x.raw)) clamped[static_cast<std::size_t>(x.addr)] = true;
        VectorStep rd;
        rd.kind = VectorStep::Kind::kReadReg;
        rd.addr = x.addr;
        rd.raw = dp.regs().get(reg);
        script.push_back(rd);
      } else if (x.addr == kStatusAddr) {
        dp.clear_status();
      } else if (x.addr == kCtrlAddr) {
        dp.reset_state();
      } else {
        ++r.refused;
        VectorStep rd;  // reading the unmapped address is refused as well
        rd.kind = VectorStep::Kind::kReadReg;
        rd.addr = x.addr;
        rd.refused = true;
        script.push_back(rd);
        ++r.refused;
      }
    }
    if (i == stream.inputs.size()) break;
    VectorStep st;
    st.kind = VectorStep::Kind::kSample;
    st.record.in = stream.inputs[i];
    st.record.out = dp.step(stream.inputs[i]);
    script.push_back(st);
  }
  r.regs_clamped = static_cast<int>(std::count(clamped.begin(), clamped.end(), true));
  // A register can clamp when its legal range or its format is narrower than the 32-bit bus.
  model::Datapath probe;
  for (int k = 0; k < model::kRegCount; ++k) {
    const auto reg = static_cast<model::Reg>(k);
    const bool hi = probe.write_reg(reg, std::numeric_limits<std::int32_t>::max());
    const bool lo = probe.write_reg(reg, std::numeric_limits<std::int32_t>::min());
    if (hi || lo) ++r.regs_clampable;
  }
  if (reach) *reach = r;
  return script;
}

ModelStream corner_stream(const ModelStream& base) {
  ModelStream s;
  const model::Datapath reset_state;
  for (int k = 0; k < model::kRegCount; ++k) {
    const auto reg = static_cast<model::Reg>(k);
    s.writes.push_back({0, k, std::numeric_limits<std::int32_t>::max()});
    s.writes.push_back({0, k, std::numeric_limits<std::int32_t>::min()});
    s.writes.push_back({0, k, reset_state.regs().get(reg)});
  }
  s.writes.push_back({0, kCtrlAddr + 1, 1});  // unmapped: refused, ProtoErr in the next status byte
  s.writes.push_back({0, kStatusAddr, 0});    // the stream below starts from a clear status
  s.inputs = base.inputs;
  const std::size_t half = base.inputs.size() / 2;
  for (const StreamWrite& w : base.writes) {
    if (w.before_sample < half) s.writes.push_back(w);
  }
  s.pin_resets.push_back(half);
  // After the pin reset the registers are at their reset values again: repeat the writes made before it.
  for (const StreamWrite& w : base.writes) {
    if (w.before_sample < half && w.addr < model::kRegCount) s.writes.push_back({half, w.addr, w.raw});
  }
  for (const StreamWrite& w : base.writes) {
    if (w.before_sample >= half) s.writes.push_back(w);
  }
  append_rejection_segment(s);
  // Every register at the top, then the bottom of its legal range, each under full-scale inputs of
  // both signs: the calibration, AHRS and fusion casts clip (status bits the base misses).
  model::ChipInput hi;
  hi.accel = {32767, 32767, 32767};
  hi.gyro = {1000, -1000, 1000};
  hi.mag = {32767, -32768, 32767};
  for (auto& c : hi.cam) c = {127, 127, 255};
  hi.fix_valid = 1;
  hi.fix_pos = {std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::min(),
                std::numeric_limits<std::int32_t>::max()};
  hi.fix_moment = {std::numeric_limits<std::int32_t>::max(), 0, 0};
  model::ChipInput lo = hi;
  lo.accel = {-32768, -32768, -32768};
  lo.mag = {-32768, 32767, -32768};
  for (auto& c : lo.cam) c = {-128, -128, 255};
  for (const std::int64_t v : {std::int64_t{std::numeric_limits<std::int32_t>::max()},
                               std::int64_t{std::numeric_limits<std::int32_t>::min()}}) {
    for (int k = 0; k < model::kRegCount; ++k) s.writes.push_back({s.inputs.size(), k, v});
    s.writes.push_back({s.inputs.size(), kCtrlAddr, 0});
    for (int i = 0; i < kExtremeSamples; ++i) s.inputs.push_back(i % 2 ? lo : hi);
  }
  s.pin_resets.insert(s.pin_resets.end(), base.pin_resets.begin(), base.pin_resets.end());
  std::stable_sort(s.writes.begin(), s.writes.end(),
                   [](const StreamWrite& a, const StreamWrite& b) { return a.before_sample < b.before_sample; });
  std::sort(s.pin_resets.begin(), s.pin_resets.end());
  return s;
}

}  // namespace wf::host
