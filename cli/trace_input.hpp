#pragma once
// The chip trace a subcommand is given: a trace file (.csv / .hex), a run directory's trace.csv, or the
// trace the chip driver makes of a run directory (host::make_run_trace). Shared by `cosim` and `vectors`.
#include "host/chip_driver/chip.hpp"
#include "model/record/trace_io.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace wf::cli {

/// A loaded trace and where it came from.
struct TraceInput {
  model::Trace trace;   ///< registers and records
  std::string path;     ///< the trace file read, or the run directory the trace was made of
  std::string method;   ///< chip method the trace was made for; empty when a file was read
};

/// The command-line options that name a trace input (add_trace_input_options).
struct TraceInputArgs {
  std::string input;       ///< trace file or run directory
  std::string method;      ///< run directory: chip method to make the trace for
  std::string config;      ///< made traces: TOML overrides of the configuration
  bool no_verify = false;  ///< made traces: skip the meta.json check of the run's files
};

/// Adds the trace input options to `sub`: the positional input (`input_help` describes it), --method,
/// --config and --no-verify. Returns the positional option (e.g. to make it required).
CLI::Option* add_trace_input_options(CLI::App& sub, TraceInputArgs& args, const std::string& input_help);

/// Loads `a.input`: a trace file; RUN_DIR/trace.csv when present and no method is given; otherwise the
/// trace of the run made for the method (default odometry-imu) with the config overrides, each run file
/// checked against meta.json unless no_verify, on the chip `make_chip` makes (empty: the fixed-point
/// model). Errors are UserError naming the file.
TraceInput load_trace_input(const TraceInputArgs& a, const host::ChipMaker& make_chip = {});

/// True when load_trace_input(a) makes the trace with the chip driver (a run directory without
/// trace.csv, or --method given), false when it reads a trace file.
bool makes_trace(const TraceInputArgs& a);

}  // namespace wf::cli
