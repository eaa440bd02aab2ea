#pragma once
// The checked-in golden traces (golden/traces/): three short chip I/O record traces that pin the model's
// arithmetic. Any change of a trace is a deliberate regeneration (tests/model/test_model_golden_traces).
#include "model/record/trace_io.hpp"

#include <string>
#include <vector>

namespace wf::host {

/// Names of the golden traces (file golden/traces/<name>.csv).
std::vector<std::string> golden_trace_names();

/// Builds golden trace `name` from scratch (simulation + chip model, or directed corner cases).
model::Trace make_golden_trace(const std::string& name);

/// The trace as the CSV text that is checked in.
std::string golden_trace_csv(const std::string& name);

}  // namespace wf::host
