// `wcefuse vectors RUN_DIR|TRACE -o DIR` and `wcefuse vectors --corners -o DIR`: pin-level test vectors of
// rtl/wf_chip.sv (docs/chip-pins.md, "Vector files"): vectors.hex, vectors.stil and manifest.json, streamed
// by host/vectors. A trace's expected outputs are its recorded ones; the corner set's come from the model.
#include "cli/command.hpp"
#include "cli/rtl_available.hpp"
#include "cli/trace_input.hpp"
#include "golden/common/io/format_error.hpp"
#include "golden/common/io/sha256.hpp"
#include "host/vectors/coverage.hpp"
#include "host/vectors/model_script.hpp"
#include "host/vectors/pin_vectors.hpp"
#include "host/vectors/vector_files.hpp"
#include "model/record/trace_io.hpp"
#if WF_HAVE_RTL
#include "tb/cosim/stimulus.hpp"
#endif

#include <fmt/core.h>

#include <chrono>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace {

struct VectorArgs {
  wf::cli::TraceInputArgs in;
  std::string output;
  bool corners = false;
  std::string source_dir = WF_SOURCE_DIR;
  wf::host::VectorSettings settings;
};

/// SHA-256 of a trace in its CSV form (a trace made of a run directory, or the corner set's records).
std::string trace_hash(const wf::model::Trace& t) {
  std::ostringstream os;
  wf::model::write_trace_csv(os, t);
  return wf::golden::io::sha256_hex(os.str());
}

/// The corner set: the co-simulation's directed corners (tb/cosim) inside host::corner_stream. The corner
/// stimulus lives in the co-simulation library, so a build without the verilated RTL has no corner set.
std::vector<wf::host::VectorStep> corner_script(wf::host::ScriptReach& reach, wf::model::Trace& records) {
#if !WF_HAVE_RTL
  (void)reach;
  (void)records;
  throw wf::cli::UserError(std::string("vectors --corners: ") + wf::cli::kNoRtlMessage);
#else
  const wf::tb::Stimulus base = wf::tb::corner_stimulus();
  wf::host::ModelStream s;
  s.inputs = base.inputs;
  for (const auto& w : base.writes) s.writes.push_back({w.before_sample, w.addr, w.raw});
  auto script = wf::host::model_script(wf::host::corner_stream(s), &reach);
  for (const auto& st : script) {
    if (st.kind == wf::host::VectorStep::Kind::kSample) records.records.push_back(st.record);
  }
  return script;
#endif
}

void run_vectors(const VectorArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  wf::host::VectorProvenance p;
  p.tool_version = WF_VERSION;
  p.rtl_sha256 = wf::host::rtl_hash(a.source_dir);
  std::vector<wf::host::VectorStep> script;
  std::string reach_line;
  if (a.corners) {
    if (!a.in.input.empty()) throw wf::cli::UserError("--corners takes no trace or run directory");
    wf::host::ScriptReach reach;
    wf::model::Trace records;
    script = corner_script(reach, records);
    p.trace_path = "corner set (tb/cosim corner_stimulus in host::corner_stream)";
    p.trace_sha256 = trace_hash(records);
    p.model = "fixed model (model::Datapath)";
    reach_line = fmt::format("registers clamped {}/{}, refused transactions {}, pin resets {}", reach.regs_clamped,
                             reach.regs_clampable, reach.refused, reach.pin_resets);
  } else {
    if (a.in.input.empty()) throw wf::cli::UserError("give a trace, a run directory or --corners");
    const wf::cli::TraceInput in = wf::cli::load_trace_input(a.in);
    if (!in.method.empty()) {
      fmt::print("trace made by the chip model ({}), {} records\n", in.method, in.trace.records.size());
    }
    script = wf::host::trace_script(in.trace, a.settings);
    p.trace_path = in.path;
    p.trace_sha256 = in.method.empty() ? wf::golden::io::sha256_file(in.path) : trace_hash(in.trace);
    for (const auto& [k, val] : in.trace.meta) {
      if (k == "model") p.model = val;
    }
  }
  if (a.corners && a.settings.max_samples > 0) {
    // A prefix of the corner set: the register corners and the first N samples.
    std::vector<wf::host::VectorStep> cut;
    std::size_t n = 0;
    for (const auto& st : script) {
      if (st.kind == wf::host::VectorStep::Kind::kSample && n++ >= a.settings.max_samples) break;
      cut.push_back(st);
    }
    script = std::move(cut);
  }
  p.coverage = wf::host::status_coverage(script);
  wf::host::VectorCounts c;
  std::filesystem::path manifest;
  try {
    wf::host::VectorFileWriter w(a.output, a.settings, p);
    c = wf::host::generate_vectors(script, a.settings, w);
    manifest = w.finish(c);
  } catch (const std::invalid_argument& e) {
    throw wf::cli::UserError(e.what());
  } catch (const wf::golden::io::IoError& e) {
    throw wf::cli::UserError(e.what());
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("wrote {} vectors ({} samples, {} transactions) to {} ({}) in {:.2f} s\n", c.cycles, c.samples,
             c.transactions, a.output, manifest.string(), s);
  fmt::print("coverage: {}\n", wf::host::coverage_line(p.coverage));
  if (!reach_line.empty()) fmt::print("reach: {}\n", reach_line);
}

void setup_vectors(CLI::App& app) {
  auto args = std::make_shared<VectorArgs>();
  auto* sub = app.add_subcommand("vectors", "Write pin-level test vectors of wf_chip from a chip trace");
  wf::cli::add_trace_input_options(*sub, args->in,
                                   "Chip trace (CSV from `wcefuse trace`, golden/traces/*.csv, or .hex) or run "
                                   "directory (its trace.csv, or the trace made for --method)");
  sub->add_option("-o,--output", args->output, "Output directory")->required();
  sub->add_flag("--corners", args->corners,
                "The corner set instead of a trace: register extremes, an unmapped address, a pin reset, the "
                "directed corner stream; expected outputs from the fixed model");
  sub->add_option("--samples", args->settings.max_samples, "Use only the first N records (0 = all)");
  sub->add_option("--period-ns", args->settings.period_ns, "Tester period of one vector [ns]");
  sub->add_option("--sck-half", args->settings.clk_per_sck_half, "clk cycles per SCK phase");
  sub->add_option("--wait-cycles", args->settings.sample_wait_cycles, "clk cycles from WriteIn to ReadOut");
  sub->add_flag("--program-only", args->settings.program_only,
                "Trace: reset and register programming (and read-back) only, no samples");
  sub->add_flag("!--no-readback", args->settings.read_back_regs, "Do not read the registers back");
  sub->add_option("--source-dir", args->source_dir, "Source tree whose rtl/wf_rtl.f is hashed into the manifest");
  sub->callback([args] { run_vectors(*args); });
}

}  // namespace

WF_CLI_COMMAND("vectors", setup_vectors);
