// Lock-step co-simulation of wf_top against the fixed model: every output field of every
// sample must be equal. Default run: directed corner cases plus 100 000 constrained-random samples;
// the slow binary (test_cosim_top_slow) runs 1 000 000.
#include <gtest/gtest.h>

#include "tb/cosim/lockstep.hpp"
#include "tb/cosim/record_pipe.hpp"
#include "tb/cosim/rtl_chip.hpp"
#include "tb/cosim/stimulus.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace {

using wf::tb::LockstepReport;

#ifndef WF_COSIM_RANDOM_SAMPLES
#define WF_COSIM_RANDOM_SAMPLES 100000
#endif

/// Runs one stimulus against the model and prints the figures docs/rtl.md reports.
LockstepReport run(const wf::tb::Stimulus& s, const char* name) {
  wf::model::Datapath dp;
  wf::tb::LockstepOptions opt;
  // The waveform of a mismatch goes to the temporary directory (tests run in the source tree).
  opt.fst_path = (std::filesystem::temp_directory_path() / (std::string("wf_cosim_mismatch_") + name + ".fst")).string();
  const LockstepReport r = wf::tb::run_lockstep(s.inputs, s.writes, wf::tb::model_reference(dp), opt);
  std::printf("[%s] samples %zu, mismatches %zu, cycles/sample %.1f (max %llu), %.0f samples/s\n", name,
              r.samples, r.mismatches, r.cycles_per_sample(),
              static_cast<unsigned long long>(r.max_sample_cycles), r.samples_per_second());
  if (r.first) std::printf("[%s] first mismatch: %s\n", name, r.first->describe().c_str());
  return r;
}

TEST(CosimTop, ResetValuesMatchTheModel) {
  wf::tb::RtlChip chip;
  const wf::model::RegisterFile regs;
  for (int k = 0; k < wf::model::kRegCount; ++k) {
    EXPECT_EQ(chip.read_reg(k), regs.get(static_cast<wf::model::Reg>(k)))
        << wf::model::kRegs[k].name;
  }
  EXPECT_EQ(chip.read_reg(wf::tb::kStatusAddr), 0);
}

TEST(CosimTop, OutOfRangeWritesClampAndFlag) {
  wf::tb::RtlChip chip;
  wf::model::Datapath dp;
  for (int k = 0; k < wf::model::kRegCount; ++k) {
    for (const std::int64_t raw : {std::int64_t{INT32_MIN}, std::int64_t{-1}, std::int64_t{INT32_MAX}}) {
      chip.write_reg(k, raw);
      dp.write_reg(static_cast<wf::model::Reg>(k), raw);
      ASSERT_EQ(chip.read_reg(k), dp.regs().get(static_cast<wf::model::Reg>(k)))
          << wf::model::kRegs[k].name << " <- " << raw;
    }
  }
  const wf::model::ChipOutput want = dp.step({});
  EXPECT_EQ(chip.step({}).status, want.status);
  EXPECT_NE(want.status & wf::model::sticky::RegClamp, 0u);
  EXPECT_TRUE(chip.write_reg(wf::tb::kCtrlAddr + 1, 0)) << "an unmapped address must raise reg_err_o";
}

/// The capsule at rest: level (1 g on z) in a fixed field, no rotation.
wf::model::ChipInput at_rest() {
  wf::model::ChipInput rest;
  rest.accel = {0, 0, 16384};
  rest.mag = {300, 0, 200};
  return rest;
}

/// Three samples at rest, then 20 turning at the raw gyro rate `gyro`: the RTL must match the model.
void expect_held_rate_matches(const std::array<std::int64_t, 3>& gyro, const char* name) {
  wf::tb::Stimulus s;
  s.inputs.assign(3, at_rest());
  wf::model::ChipInput in = at_rest();
  in.gyro = gyro;
  s.inputs.insert(s.inputs.end(), 20, in);
  const LockstepReport r = run(s, name);
  EXPECT_EQ(r.mismatches, 0u) << r.first->describe();
}

TEST(CosimTop, SmallGyroRate) { expect_held_rate_matches({100, -50, 25}, "gyro"); }

TEST(CosimTop, GyroOverRange) { expect_held_rate_matches({32767, -32768, 32767}, "overrange"); }

TEST(CosimTop, CornerCases) {
  const LockstepReport r = run(wf::tb::corner_stimulus(), "corner");
  EXPECT_EQ(r.mismatches, 0u) << r.first->describe();
  EXPECT_GT(r.samples, 0u);
}

TEST(CosimTop, TraceRoundTripAgainstModelAndRecordedOutputs) {
  // A trace as `wcefuse trace` writes it: registers plus records with the model's outputs.
  const wf::tb::Stimulus s = wf::tb::random_stimulus(99, 2000);
  wf::model::Trace t;
  wf::model::Datapath dp;
  for (int k = 0; k < wf::model::kRegCount; ++k) t.regs[static_cast<std::size_t>(k)] = dp.regs().get(static_cast<wf::model::Reg>(k));
  t.regs[static_cast<std::size_t>(wf::model::Reg::FuseEnable)] = 1;
  for (const auto& w : wf::tb::trace_writes(t)) wf::tb::model_reference(dp).write(w.addr, w.raw);
  for (const auto& in : s.inputs) t.records.push_back({in, dp.step(in)});
  std::stringstream csv;
  wf::model::write_trace_csv(csv, t);
  const wf::model::Trace back = wf::model::read_trace_csv(csv);
  wf::tb::LockstepOptions opt;
  opt.fst_path.clear();
  for (const auto ref : {wf::tb::TraceReference::kModel, wf::tb::TraceReference::kTrace}) {
    const LockstepReport r = wf::tb::cosim_trace(back, ref, opt);
    EXPECT_EQ(r.samples, s.inputs.size());
    EXPECT_EQ(r.mismatches, 0u) << r.first->describe();
  }
}

TEST(CosimTop, MismatchStopsAndWritesWaveformFromTracedBuild) {
  // A reference that is wrong at one sample: the run must stop there, name the field and write the FST
  // of the samples around it (re-run on the traced build; the fast build has no tracing).
  const wf::tb::Stimulus s = wf::tb::random_stimulus(7, 40);
  constexpr std::size_t kWrongSample = 12;
  wf::model::Datapath dp;
  const wf::tb::Reference model = wf::tb::model_reference(dp);
  std::size_t k = 0;
  wf::tb::Reference wrong = model;
  wrong.step = [&](const wf::model::ChipInput& in) {
    wf::model::ChipOutput out = model.step(in);
    if (k++ == kWrongSample) out.dist ^= 1;
    return out;
  };
  wf::tb::LockstepOptions opt;
  opt.fst_path = (std::filesystem::temp_directory_path() / "wf_cosim_mismatch_test.fst").string();
  std::filesystem::remove(opt.fst_path);
  const LockstepReport r = wf::tb::run_lockstep(s.inputs, s.writes, wrong, opt);
  ASSERT_TRUE(r.first.has_value());
  EXPECT_EQ(r.first->sample, kWrongSample);
  EXPECT_EQ(r.first->field, "dist");
  EXPECT_EQ(r.samples, kWrongSample + 1);
  EXPECT_EQ(r.first->fst_path, opt.fst_path);
  ASSERT_TRUE(std::filesystem::exists(opt.fst_path));
  EXPECT_GT(std::filesystem::file_size(opt.fst_path), 0u);
  std::filesystem::remove(opt.fst_path);
}

TEST(CosimTop, TraceMadeOnAnotherThroughThePipe) {
  // `wcefuse cosim RUN --threads 2`: the chip driver's chip (PipeChip) makes the records on one thread,
  // cosim_stream co-simulates them on this one; against the re-run model and the recorded outputs.
  const wf::tb::Stimulus s = wf::tb::random_stimulus(5, 3000);  // several chunks of the pipe
  for (const auto ref : {wf::tb::TraceReference::kModel, wf::tb::TraceReference::kTrace}) {
    wf::tb::RecordPipe pipe;
    std::thread maker([&] {
      wf::tb::PipeChip chip(pipe);
      chip.write_reg(wf::model::Reg::FuseEnable, 1);
      for (const auto& in : s.inputs) chip.step(in);
      pipe.finish();
    });
    wf::tb::LockstepOptions opt;
    opt.fst_path.clear();
    const LockstepReport r = wf::tb::cosim_stream(pipe, ref, opt);
    maker.join();
    EXPECT_EQ(r.samples, s.inputs.size());
    EXPECT_EQ(r.mismatches, 0u) << r.first->describe();
  }
}

TEST(CosimTop, PipeMismatchStopsTheMaker) {
  // A recorded output wrong at one sample: the run stops there with the waveform, and the maker, which
  // has more records than the pipe holds, is stopped by PipeCancelled instead of blocking.
  const wf::tb::Stimulus s = wf::tb::random_stimulus(11, 50);
  constexpr std::size_t kWrongSample = 20;
  constexpr std::size_t kMakerRecords = 200000;
  wf::tb::RecordPipe pipe;
  bool cancelled = false;
  std::thread maker([&] {
    wf::model::Datapath dp;
    try {
      pipe.set_regs(wf::host::ModelChip(dp).regs());
      for (std::size_t k = 0; k < kMakerRecords; ++k) {
        const wf::model::ChipInput& in = s.inputs[k % s.inputs.size()];
        wf::model::ChipRecord rec{in, dp.step(in)};
        if (k == kWrongSample) rec.out.dist ^= 1;
        pipe.push(rec);
      }
    } catch (const wf::tb::PipeCancelled&) {
      cancelled = true;
    }
    pipe.finish();
  });
  wf::tb::LockstepOptions opt;
  opt.fst_path = (std::filesystem::temp_directory_path() / "wf_cosim_mismatch_pipe.fst").string();
  std::filesystem::remove(opt.fst_path);
  const LockstepReport r = wf::tb::cosim_stream(pipe, wf::tb::TraceReference::kTrace, opt);
  maker.join();
  ASSERT_TRUE(r.first.has_value());
  EXPECT_EQ(r.first->sample, kWrongSample);
  EXPECT_EQ(r.first->field, "dist");
  EXPECT_EQ(r.samples, kWrongSample + 1);
  EXPECT_TRUE(cancelled);
  ASSERT_TRUE(std::filesystem::exists(opt.fst_path));
  std::filesystem::remove(opt.fst_path);
}

TEST(CosimTop, FastBuildHasNoTracing) {
  wf::tb::RtlChip chip;
  EXPECT_THROW(chip.trace_open("unused.fst"), std::logic_error);
}

TEST(CosimTop, ConstrainedRandom) {
  const std::size_t n = WF_COSIM_RANDOM_SAMPLES;
  const std::size_t chunk = 25000;  // several seeds: several independent streams
  std::size_t done = 0;
  for (std::uint64_t seed = 1; done < n; ++seed) {
    const std::size_t len = std::min(chunk, n - done);
    const LockstepReport r = run(wf::tb::random_stimulus(seed, len), "random");
    ASSERT_EQ(r.mismatches, 0u) << "seed " << seed << ": " << r.first->describe();
    ASSERT_EQ(r.samples, len);
    done += len;
  }
}

}  // namespace
