// Trace input of `cosim` and `vectors` (cli/trace_input.hpp).
#include "cli/trace_input.hpp"

#include "cli/command.hpp"
#include "cli/run_input.hpp"
#include "golden/common/io/format_error.hpp"
#include "host/chip_driver/run_trace.hpp"

#include <filesystem>
#include <stdexcept>
#include <utility>

namespace wf::cli {

namespace {

/// The trace file a run directory may hold (`wcefuse trace RUN -o RUN/trace.csv`).
constexpr const char* kRunTraceFile = "trace.csv";

/// Reads a trace file through the one trace-file reader; its errors name the file and line.
model::Trace read_trace_file(const std::filesystem::path& p) {
  try {
    return host::read_trace_file(p);
  } catch (const golden::io::FormatError& e) {
    throw UserError(e.what());
  } catch (const golden::io::IoError& e) {
    throw UserError(e.what());
  }
}

}  // namespace

CLI::Option* add_trace_input_options(CLI::App& sub, TraceInputArgs& args, const std::string& input_help) {
  CLI::Option* input = sub.add_option("input", args.input, input_help);
  sub.add_option("--method,-m", args.method,
                 "Run directory only: make the trace of this chip method (odometry-imu, odometry-mag, "
                 "magnetofuse); default: RUN_DIR/trace.csv if present, else odometry-imu");
  add_config_option(sub, args.config, "made traces");
  sub.add_flag("--no-verify", args.no_verify,
               "Made traces: do not check the run's files against meta.json (for a file edited on purpose)");
  return input;
}

bool makes_trace(const TraceInputArgs& a) {
  const std::filesystem::path p(a.input);
  return std::filesystem::is_directory(p) && (!a.method.empty() || !std::filesystem::exists(p / kRunTraceFile));
}

TraceInput load_trace_input(const TraceInputArgs& a, const host::ChipMaker& make_chip) {
  const std::string& input = a.input;
  const std::string& method = a.method;
  const std::string& config = a.config;
  const bool no_verify = a.no_verify;
  const std::filesystem::path p(input);
  if (!std::filesystem::is_directory(p)) {
    if (!method.empty()) throw UserError("--method applies to a run directory, not to a trace file");
    return {read_trace_file(p), input, ""};
  }
  if (!makes_trace(a)) {
    return {read_trace_file(p / kRunTraceFile), (p / kRunTraceFile).string(), ""};
  }
  const std::string m = method.empty() ? "odometry-imu" : method;
  print_integrity_note(input, !no_verify);
  const golden::Config cfg = load_cli_config(config, "");
  try {
    model::Trace t = host::make_run_trace(input, cfg, host::parse_chip_method(m), !no_verify, make_chip);
    if (t.records.empty()) throw UserError(input + ": the run has no samples");
    return {std::move(t), input, m};
  } catch (const std::invalid_argument& e) {
    throw UserError(e.what());
  }
}

}  // namespace wf::cli
