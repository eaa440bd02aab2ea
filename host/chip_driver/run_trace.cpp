// make_run_trace: run directory -> chip driver -> trace with provenance.
#include "host/chip_driver/run_trace.hpp"

#include "golden/common/io/format_error.hpp"
#include "golden/common/io/limits.hpp"
#include "golden/common/io/run_dir.hpp"

#include <sstream>

namespace wf::host {

model::Trace make_run_trace(const std::string& run_dir, const golden::Config& config, ChipMethod method,
                            bool verify_checksums, const ChipMaker& make_chip) {
  golden::io::ReadOptions read;
  read.verify_checksums = verify_checksums;
  read.sample_period_s = config.belt.sample_period_s;
  read.capsule_timer_hz = config.capsule.timer_hz;
  const golden::RunData run = golden::io::read_run_directory(run_dir, read);
  model::Trace trace = run_fixed(run, config, method, make_chip).trace;
  trace.meta.emplace_back("scenario", run.scenario_name);
  trace.meta.emplace_back("seed", std::to_string(run.seed));
  return trace;
}

model::Trace read_trace_file(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw golden::io::IoError("cannot read " + file.string() + ": no such file");
  std::istringstream in(golden::io::read_file_bounded(file, golden::io::kMaxTraceFileBytes, "chip trace"));
  model::Trace trace;
  try {
    trace = file.extension() == ".hex" ? model::read_trace_hex(in) : model::read_trace_csv(in);
  } catch (const model::TraceError& e) {
    throw golden::io::FormatError(file, e.line > 0 ? static_cast<std::size_t>(e.line) : 0, "", e.reason);
  }
  if (trace.records.empty()) throw golden::io::FormatError(file, 0, "", "no records (empty or header-only trace)");
  return trace;
}

}  // namespace wf::host
