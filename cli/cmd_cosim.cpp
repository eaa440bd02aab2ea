// `wcefuse cosim RUN_DIR|TRACE [--method M] [--config FILE] [--reference model|trace] [--fst FILE]`:
// lock-step co-simulation of the RTL (verilated wf_top) against the fixed model on a chip I/O trace;
// prints samples compared, mismatches, cycles per sample and simulation speed, and the first mismatch
// with its FST waveform. A RUN_DIR is read as RUN_DIR/trace.csv when it has one and no --method is
// given; otherwise the chip driver makes the run's trace for --method (default odometry-imu) first,
// exactly as `wcefuse trace` would write it.
#include "cli/command.hpp"
#include "cli/rtl_available.hpp"
#include "cli/trace_input.hpp"
#include "model/record/trace_io.hpp"
#if WF_HAVE_RTL
#include "tb/cosim/stimulus.hpp"
#endif

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>

namespace {

struct CosimArgs {
  wf::cli::TraceInputArgs in;
  std::string reference = "model";
  std::string fst = "cosim_mismatch.fst";
};

/// The trace to co-simulate (cli/trace_input.hpp).
wf::model::Trace load_trace(const CosimArgs& a) {
  wf::cli::TraceInput t = wf::cli::load_trace_input(a.in);
  if (!t.method.empty()) {
    fmt::print("trace              made by the chip model ({}), {} records\n", t.method, t.trace.records.size());
  }
  return std::move(t.trace);
}

void run_cosim(const CosimArgs& a) {
  if (a.reference != "model" && a.reference != "trace") {
    throw wf::cli::UserError("--reference must be model or trace, not " + a.reference);
  }
  if (!wf::cli::kHaveRtl) throw wf::cli::UserError(std::string("cosim: ") + wf::cli::kNoRtlMessage);
  const wf::model::Trace trace = load_trace(a);
#if WF_HAVE_RTL
  wf::tb::LockstepOptions opt;
  opt.fst_path = a.fst;
  const auto ref = a.reference == "model" ? wf::tb::TraceReference::kModel : wf::tb::TraceReference::kTrace;
  const wf::tb::LockstepReport r = wf::tb::cosim_trace(trace, ref, opt);
  fmt::print("samples compared   {}\n", r.samples);
  fmt::print("mismatches         {}\n", r.mismatches);
  fmt::print("cycles compared    {}\n", r.cycles);
  fmt::print("cycles per sample  {:.1f} (max {})\n", r.cycles_per_sample(), r.max_sample_cycles);
  fmt::print("simulation speed   {:.0f} samples/s ({:.2f} s)\n", r.samples_per_second(), r.seconds);
  if (r.first) {
    fmt::print("first mismatch     {}\n", r.first->describe());
    throw wf::cli::UserError("RTL and model disagree", 2);
  }
#else
  (void)trace;
#endif
}

void setup_cosim(CLI::App& app) {
  auto args = std::make_shared<CosimArgs>();
  auto* sub = app.add_subcommand("cosim", "Co-simulate the RTL against the fixed model on a chip trace");
  wf::cli::add_trace_input_options(*sub, args->in,
                                   "Run directory (its trace.csv, or the trace made for --method) or trace file "
                                   "(.csv / .hex)")
      ->required();
  sub->add_option("--reference", args->reference, "Expected outputs: model (re-run) or trace (recorded)");
  sub->add_option("--fst", args->fst, "FST waveform written around the first mismatch");
  sub->callback([args] { run_cosim(*args); });
}

}  // namespace

WF_CLI_COMMAND("cosim", setup_cosim);
