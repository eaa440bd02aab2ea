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

TraceInput load_trace_input(const std::string& input, const std::string& method, const std::string& config,
                            bool no_verify) {
  const std::filesystem::path p(input);
  if (!std::filesystem::is_directory(p)) {
    if (!method.empty()) throw UserError("--method applies to a run directory, not to a trace file");
    return {read_trace_file(p), input, ""};
  }
  if (method.empty() && std::filesystem::exists(p / kRunTraceFile)) {
    return {read_trace_file(p / kRunTraceFile), (p / kRunTraceFile).string(), ""};
  }
  const std::string m = method.empty() ? "odometry-imu" : method;
  print_integrity_note(input, !no_verify);
  const golden::Config cfg = load_cli_config(config, "");
  try {
    model::Trace t = host::make_run_trace(input, cfg, host::parse_chip_method(m), !no_verify);
    if (t.records.empty()) throw UserError(input + ": the run has no samples");
    return {std::move(t), input, m};
  } catch (const std::invalid_argument& e) {
    throw UserError(e.what());
  }
}

}  // namespace wf::cli
