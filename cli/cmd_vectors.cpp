// `wcefuse vectors TRACE -o DIR`: pin-level test vectors of rtl/wf_chip.sv from a chip trace (CSV, or hex
// when the name ends in .hex): hex files, vectors.stil and manifest.json, through host/vectors.
#include "cli/command.hpp"
#include "golden/common/io/format_error.hpp"
#include "golden/common/io/sha256.hpp"
#include "host/chip_driver/run_trace.hpp"
#include "host/vectors/coverage.hpp"
#include "host/vectors/pin_vectors.hpp"
#include "host/vectors/vector_files.hpp"
#include "model/record/trace_io.hpp"

#include <fmt/core.h>

#include <fstream>
#include <memory>
#include <stdexcept>

namespace {

struct VectorArgs {
  std::string trace;
  std::string output;
  std::string source_dir = WF_SOURCE_DIR;
  wf::host::VectorSettings settings;
};

void run_vectors(const VectorArgs& a) {
  wf::model::Trace trace;
  try {
    trace = wf::host::read_trace_file(a.trace);
  } catch (const wf::golden::io::FormatError& e) {
    throw wf::cli::UserError(e.what());
  } catch (const wf::golden::io::IoError& e) {
    throw wf::cli::UserError(e.what());
  }
  wf::host::VectorSet v;
  try {
    v = wf::host::build_vectors(trace, a.settings);
  } catch (const std::invalid_argument& e) {
    throw wf::cli::UserError(e.what());
  }
  wf::host::VectorProvenance p;
  p.trace_path = a.trace;
  p.trace_sha256 = wf::golden::io::sha256_file(a.trace);
  p.tool_version = WF_VERSION;
  p.rtl_sha256 = wf::host::rtl_hash(a.source_dir);
  for (const auto& [k, val] : trace.meta) {
    if (k == "model") p.model = val;
  }
  p.coverage = wf::host::status_coverage(trace, v.samples);
  const auto manifest = wf::host::write_vector_files(a.output, v, a.settings, p);
  fmt::print("wrote {} vectors ({} samples, {} transactions) to {} ({})\n", v.cycles.size(), v.samples,
             v.transactions, a.output, manifest.string());
  fmt::print("coverage: {}\n", wf::host::coverage_line(p.coverage));
}

void setup_vectors(CLI::App& app) {
  auto args = std::make_shared<VectorArgs>();
  auto* sub = app.add_subcommand("vectors", "Write pin-level test vectors of wf_chip from a chip trace");
  sub->add_option("trace", args->trace, "Chip trace (CSV from `wcefuse trace`, golden/traces/*.csv, or .hex)")
      ->required();
  sub->add_option("-o,--output", args->output, "Output directory")->required();
  sub->add_option("--samples", args->settings.max_samples, "Use only the first N records (0 = all)");
  sub->add_option("--period-ns", args->settings.period_ns, "Tester period of one vector [ns]");
  sub->add_option("--sck-half", args->settings.clk_per_sck_half, "clk cycles per SCK phase");
  sub->add_option("--wait-cycles", args->settings.sample_wait_cycles, "clk cycles from WriteIn to ReadOut");
  sub->add_flag("!--no-readback", args->settings.read_back_regs, "Do not read the registers back");
  sub->add_option("--source-dir", args->source_dir, "Source tree whose rtl/wf_rtl.f is hashed into the manifest");
  sub->callback([args] { run_vectors(*args); });
}

}  // namespace

WF_CLI_COMMAND("vectors", setup_vectors);
