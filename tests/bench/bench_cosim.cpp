// Speed of the RTL co-simulation on one chip trace: the lock-step run against the fixed model, the
// verilated chip alone, and the fixed model alone as the baseline, all measured in the same run. Prints
// samples/s of each, their ratios, the clock cycles per sample (every cycle the harness ran, handshakes
// included) and the 8-hour exam's projected lock-step time. The default trace is the exam's own
// (tests/bench/data/exam_8h_imu.csv: its first 500 samples, odometry-imu, the method `wcefuse cosim RUN`
// makes), since the exam's samples take more cycles than a short scenario's (docs/rtl.md, "Co-simulation
// speed"); `--trace=PATH` runs another (e.g. golden/traces/l_shape.csv). Run from the source tree (the
// paths are relative): build/bin/bench_cosim.
#include "model/datapath/datapath.hpp"
#include "model/record/trace_io.hpp"
#include "tb/cosim/rtl_chip.hpp"
#include "tb/cosim/stimulus.hpp"
#include "tests/bench/rate_reporter.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace {

/// The default trace every benchmark runs (checked in, so before/after figures use the same records).
constexpr const char* kDefaultTracePath = "tests/bench/data/exam_8h_imu.csv";
/// The command-line flag that picks another trace.
constexpr std::string_view kTraceFlag = "--trace=";

/// The trace the benchmarks run (kDefaultTracePath or the --trace= argument).
std::string& trace_path() {
  static std::string path = kDefaultTracePath;
  return path;
}
/// Samples of golden/scenarios/exam_8h.toml (8 h at 50 Hz), for the projected exam time.
constexpr double kExamSamples = 8.0 * 3600.0 * 50.0;

const wf::model::Trace& bench_trace() {
  static const wf::model::Trace trace = [] {
    std::ifstream in(trace_path());
    if (!in) throw std::runtime_error("cannot read " + trace_path() + " (run from the source tree)");
    return wf::model::read_trace_csv(in);
  }();
  return trace;
}

/// Lock-step co-simulation as `wcefuse cosim` runs it: RTL and model, every output field compared.
void BM_CosimLockstep(benchmark::State& state) {
  const wf::model::Trace& t = bench_trace();
  wf::tb::LockstepOptions opt;
  opt.fst_path.clear();
  std::uint64_t cycles = 0;
  for (auto _ : state) {
    const wf::tb::LockstepReport r = wf::tb::cosim_trace(t, wf::tb::TraceReference::kModel, opt);
    if (r.mismatches != 0) state.SkipWithError("RTL and model disagree");
    cycles += r.cycles;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(t.records.size()));
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}

/// The verilated chip alone: the trace's registers, then every record's inputs through wf_top.
void BM_RtlChipAlone(benchmark::State& state) {
  const wf::model::Trace& t = bench_trace();
  const std::vector<wf::tb::RegWrite> writes = wf::tb::trace_writes(t);
  std::uint64_t cycles = 0;
  for (auto _ : state) {
    wf::tb::RtlChip chip;
    for (const wf::tb::RegWrite& w : writes) chip.write_reg(w.addr, w.raw);
    const std::uint64_t before = chip.cycles();
    for (const wf::model::ChipRecord& r : t.records) benchmark::DoNotOptimize(chip.step(r.in));
    cycles += chip.cycles() - before;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(t.records.size()));
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.counters["cycles_per_sample"] =
      static_cast<double>(cycles) / static_cast<double>(state.iterations() * t.records.size());
}

/// Baseline: the fixed-point model alone on the same records.
void BM_ModelAlone(benchmark::State& state) {
  const wf::model::Trace& t = bench_trace();
  const std::vector<wf::tb::RegWrite> writes = wf::tb::trace_writes(t);
  for (auto _ : state) {
    wf::model::Datapath dp;
    const wf::tb::Reference ref = wf::tb::model_reference(dp);
    for (const wf::tb::RegWrite& w : writes) ref.write(w.addr, w.raw);
    for (const wf::model::ChipRecord& r : t.records) benchmark::DoNotOptimize(dp.step(r.in));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(t.records.size()));
}

BENCHMARK(BM_CosimLockstep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RtlChipAlone)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ModelAlone)->Unit(benchmark::kMillisecond);


}  // namespace

int main(int argc, char** argv) {
  // Take --trace= out before google-benchmark sees the arguments (it rejects flags it does not know).
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (arg.substr(0, kTraceFlag.size()) == kTraceFlag) {
      trace_path() = std::string(arg.substr(kTraceFlag.size()));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  const std::array<const char*, 3> names{"BM_CosimLockstep", "BM_RtlChipAlone", "BM_ModelAlone"};
  return wf::bench::run_and_report_rates(argc, argv, names, [](const std::array<double, 3>& r) {
    std::printf("%s (%zu samples): lock-step %.0f samples/s, RTL chip alone %.0f samples/s, model alone %.0f "
                "samples/s; lock-step/chip = %.2f, chip/model = %.4f; the 8-hour exam (%.0f samples) would take "
                "%.0f s of lock-step\n",
                trace_path().c_str(), bench_trace().records.size(), r[0], r[1], r[2], r[0] / r[1], r[1] / r[2],
                kExamSamples, kExamSamples / r[0]);
  });
}
