// `wcefuse cosim RUN_DIR|TRACE [--method M] [--config FILE] [--reference model|trace] [--fst FILE]`:
// lock-step co-simulation of the RTL (verilated wf_top) against the fixed model on a chip I/O trace;
// prints samples compared, mismatches, cycles per sample and simulation speed, and the first mismatch
// with its FST waveform. A RUN_DIR is read as RUN_DIR/trace.csv when it has one and no --method is
// given; otherwise the chip driver makes the run's trace for --method (default odometry-imu) first,
// exactly as `wcefuse trace` would write it. With --threads 2 (the default) a made trace is made on a
// second thread and each record co-simulated as it arrives (tb/cosim/record_pipe.hpp); same results.
#include "cli/command.hpp"
#include "cli/rtl_available.hpp"
#include "cli/trace_input.hpp"
#include "model/record/trace_io.hpp"
#if WF_HAVE_RTL
#include "tb/cosim/record_pipe.hpp"
#include "tb/cosim/stimulus.hpp"
#endif

#include <fmt/core.h>

#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>
#include <string>
#include <utility>

namespace {

struct CosimArgs {
  wf::cli::TraceInputArgs in;
  std::string reference = "model";
  std::string fst = "cosim_mismatch.fst";
  int threads = 2;  ///< 1: make the trace, then co-simulate; 2: both at once (a made trace only)
};

/// The trace to co-simulate (cli/trace_input.hpp).
wf::model::Trace load_trace(const CosimArgs& a) {
  wf::cli::TraceInput t = wf::cli::load_trace_input(a.in);
  if (!t.method.empty()) {
    fmt::print("trace              made by the chip model ({}), {} records\n", t.method, t.trace.records.size());
  }
  return std::move(t.trace);
}

#if WF_HAVE_RTL
/// Prints what a run measured; throws (exit code 2) at a mismatch.
void print_report(const wf::tb::LockstepReport& r) {
  fmt::print("samples compared   {}\n", r.samples);
  fmt::print("mismatches         {}\n", r.mismatches);
  fmt::print("cycles compared    {}\n", r.cycles);
  fmt::print("cycles per sample  {:.1f} (max {})\n", r.cycles_per_sample(), r.max_sample_cycles);
  fmt::print("simulation speed   {:.0f} samples/s ({:.2f} s)\n", r.samples_per_second(), r.seconds);
  if (r.first) {
    fmt::print("first mismatch     {}\n", r.first->describe());
    throw wf::cli::UserError("RTL and model disagree", 2);
  }
}

/// Makes the trace on a second thread while this one co-simulates each record as it arrives. An error of
/// the trace making is rethrown here once both threads have stopped; the trace summary is printed only
/// when the whole trace was made (a mismatch stops the maker).
wf::tb::LockstepReport cosim_while_making(const CosimArgs& a, wf::tb::TraceReference ref,
                                          const wf::tb::LockstepOptions& opt) {
  wf::tb::RecordPipe pipe;
  std::exception_ptr made_error;
  std::optional<wf::cli::TraceInput> made;
  std::thread maker([&] {
    try {
      made = wf::cli::load_trace_input(a.in, wf::tb::pipe_chip_maker(pipe));
    } catch (const wf::tb::PipeCancelled&) {
      // the co-simulation stopped first
    } catch (...) {
      made_error = std::current_exception();
    }
    pipe.finish();
  });
  wf::tb::LockstepReport r;
  try {
    r = wf::tb::cosim_stream(pipe, ref, opt);
  } catch (...) {
    pipe.cancel();
    maker.join();
    throw;
  }
  maker.join();
  if (made_error) std::rethrow_exception(made_error);
  if (made) fmt::print("trace              made by the chip model ({}), {} records\n", made->method, made->trace.records.size());
  return r;
}
#endif

void run_cosim(const CosimArgs& a) {
  if (a.reference != "model" && a.reference != "trace") {
    throw wf::cli::UserError("--reference must be model or trace, not " + a.reference);
  }
  if (a.threads != 1 && a.threads != 2) throw wf::cli::UserError("--threads must be 1 or 2");
  if (!wf::cli::kHaveRtl) throw wf::cli::UserError(std::string("cosim: ") + wf::cli::kNoRtlMessage);
#if WF_HAVE_RTL
  wf::tb::LockstepOptions opt;
  opt.fst_path = a.fst;
  const auto ref = a.reference == "model" ? wf::tb::TraceReference::kModel : wf::tb::TraceReference::kTrace;
  if (a.threads == 2 && wf::cli::makes_trace(a.in)) {
    print_report(cosim_while_making(a, ref, opt));
    return;
  }
  const wf::model::Trace trace = load_trace(a);
  print_report(wf::tb::cosim_trace(trace, ref, opt));
#else
  (void)load_trace;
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
  sub->add_option("--threads", args->threads,
                  "2: make a run's trace on a second thread while co-simulating it (default); 1: one after the other");
  sub->callback([args] { run_cosim(*args); });
}

}  // namespace

WF_CLI_COMMAND("cosim", setup_cosim);
