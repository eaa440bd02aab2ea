// `wcefuse trace RUN_DIR -o FILE [--method M] [--hex]`: runs the fixed-point chip model over a run and
// writes its chip I/O record trace (CSV, or hex for $readmemh benches), through host/chip_driver.
#include "cli/command.hpp"
#include "cli/run_input.hpp"
#include "golden/common/config/load.hpp"
#include "host/chip_driver/chip_driver.hpp"
#include "golden/common/io/atomic_file.hpp"
#include "golden/common/io/run_dir.hpp"
#include "host/chip_driver/run_trace.hpp"
#include "model/record/trace_io.hpp"

#include <fmt/core.h>

#include <sstream>
#include <memory>
#include <stdexcept>

namespace {

struct TraceArgs {
  std::string run_dir;
  std::string output;
  std::string method = "odometry-imu";
  std::string config;
  bool hex = false;
  bool no_verify = false;
};

void run_trace(const TraceArgs& a) {
  const wf::golden::Config config = wf::cli::load_cli_config(a.config, "");
  wf::cli::print_integrity_note(a.run_dir, !a.no_verify);
  wf::model::Trace trace;
  try {
    trace = wf::host::make_run_trace(a.run_dir, config, wf::host::parse_chip_method(a.method), !a.no_verify);
  } catch (const std::invalid_argument& e) {
    throw wf::cli::UserError(e.what());
  }
  if (trace.records.empty()) throw wf::cli::UserError(a.run_dir + ": no samples to trace; " + a.output + " not written");
  std::ostringstream out;
  if (a.hex) {
    wf::model::write_trace_hex(out, trace);
  } else {
    wf::model::write_trace_csv(out, trace);
  }
  wf::golden::io::write_file_atomic(a.output, out.str());
  fmt::print("wrote {} records ({}) to {}\n", trace.records.size(), a.method, a.output);
}

void setup_trace(CLI::App& app) {
  auto args = std::make_shared<TraceArgs>();
  auto* sub = app.add_subcommand("trace", "Write the chip I/O record trace of a run (fixed-point model)");
  sub->add_option("run_dir", args->run_dir, "Run directory (from `wcefuse simulate`)")->required();
  sub->add_option("-o,--output", args->output, "Trace file")->required();
  sub->add_option("--method,-m", args->method, "Chip method: odometry-imu, odometry-mag, magnetofuse");
  wf::cli::add_config_option(*sub, args->config);
  sub->add_flag("--hex", args->hex, "Hex ($readmemh) instead of CSV");
  wf::cli::add_no_verify_flag(*sub, args->no_verify);
  sub->callback([args] { run_trace(*args); });
}

}  // namespace

WF_CLI_COMMAND("trace", setup_trace);
