#pragma once
// The chip trace a subcommand is given: a trace file (.csv / .hex), a run directory's trace.csv, or the
// trace the chip driver makes of a run directory (host::make_run_trace). Shared by `cosim` and `vectors`.
#include "model/record/trace_io.hpp"

#include <string>

namespace wf::cli {

/// A loaded trace and where it came from.
struct TraceInput {
  model::Trace trace;   ///< registers and records
  std::string path;     ///< the trace file read, or the run directory the trace was made of
  std::string method;   ///< chip method the trace was made for; empty when a file was read
};

/// Loads `input`: a trace file; RUN_DIR/trace.csv when present and no `method` is given; otherwise the
/// trace of the run made for `method` (default odometry-imu) with the `config` overrides, each run file
/// checked against meta.json unless `no_verify`. Errors are UserError naming the file.
TraceInput load_trace_input(const std::string& input, const std::string& method, const std::string& config,
                            bool no_verify);

}  // namespace wf::cli
