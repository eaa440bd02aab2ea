// `wcefuse cosim RUN_DIR|TRACE [--reference model|trace] [--fst FILE]`: lock-step co-simulation of the
// RTL (verilated wf_top) against the fixed model on a chip I/O trace; prints samples compared,
// mismatches, cycles per sample and simulation speed, and the first mismatch with its FST waveform.
// A RUN_DIR is read as RUN_DIR/trace.csv (write it with `wcefuse trace RUN_DIR -o RUN_DIR/trace.csv`).
#include "cli/command.hpp"
#include "golden/common/io/format_error.hpp"
#include "golden/common/io/limits.hpp"
#include "model/record/trace_io.hpp"
#include "tb/cosim/stimulus.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <sstream>
#include <memory>
#include <string>

namespace {

struct CosimArgs {
  std::string input;
  std::string reference = "model";
  std::string fst = "cosim_mismatch.fst";
};

/// Reads a trace file (CSV, or hex when the name ends in .hex) or RUN_DIR/trace.csv.
wf::model::Trace load_trace(const std::string& input) {
  std::filesystem::path p(input);
  if (std::filesystem::is_directory(p)) p /= "trace.csv";
  if (!std::filesystem::exists(p)) {
    throw wf::cli::UserError("cannot read " + p.string() +
                             (std::filesystem::is_directory(input) ? " (run `wcefuse trace " + input + " -o " +
                                                                         p.string() + "` first)"
                                                                   : ""));
  }
  std::istringstream in;
  try {
    in.str(wf::golden::io::read_file_bounded(p, wf::golden::io::kMaxTraceFileBytes, "chip trace"));
  } catch (const wf::golden::io::IoError& e) {
    throw wf::cli::UserError(e.what());
  }
  wf::model::Trace trace;
  try {
    trace = p.extension() == ".hex" ? wf::model::read_trace_hex(in) : wf::model::read_trace_csv(in);
  } catch (const wf::model::TraceError& e) {
    throw wf::cli::UserError(e.line > 0 ? p.string() + ":" + std::to_string(e.line) + ": " + e.reason
                                        : p.string() + ": " + e.reason);
  }
  if (trace.records.empty()) throw wf::cli::UserError(p.string() + ": no records (empty or header-only trace)");
  return trace;
}

void run_cosim(const CosimArgs& a) {
  const wf::model::Trace trace = load_trace(a.input);
  if (a.reference != "model" && a.reference != "trace") {
    throw wf::cli::UserError("--reference must be model or trace, not " + a.reference);
  }
  wf::tb::LockstepOptions opt;
  opt.fst_path = a.fst;
  const auto ref = a.reference == "model" ? wf::tb::TraceReference::kModel : wf::tb::TraceReference::kTrace;
  const wf::tb::LockstepReport r = wf::tb::cosim_trace(trace, ref, opt);
  fmt::print("samples compared   {}\n", r.samples);
  fmt::print("mismatches         {}\n", r.mismatches);
  fmt::print("cycles per sample  {:.1f} (max {})\n", r.cycles_per_sample(), r.max_sample_cycles);
  fmt::print("simulation speed   {:.0f} samples/s ({:.2f} s)\n", r.samples_per_second(), r.seconds);
  if (r.first) {
    fmt::print("first mismatch     {}\n", r.first->describe());
    throw wf::cli::UserError("RTL and model disagree", 2);
  }
}

void setup_cosim(CLI::App& app) {
  auto args = std::make_shared<CosimArgs>();
  auto* sub = app.add_subcommand("cosim", "Co-simulate the RTL against the fixed model on a chip trace");
  sub->add_option("input", args->input, "Run directory (with trace.csv) or trace file (.csv / .hex)")->required();
  sub->add_option("--reference", args->reference, "Expected outputs: model (re-run) or trace (recorded)");
  sub->add_option("--fst", args->fst, "FST waveform written around the first mismatch");
  sub->callback([args] { run_cosim(*args); });
}

}  // namespace

WF_CLI_COMMAND("cosim", setup_cosim);
