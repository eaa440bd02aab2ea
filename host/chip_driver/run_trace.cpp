// make_run_trace: run directory -> chip driver -> trace with provenance.
#include "host/chip_driver/run_trace.hpp"

#include "golden/common/io/run_dir.hpp"

namespace wf::host {

model::Trace make_run_trace(const std::string& run_dir, const golden::Config& config, ChipMethod method,
                            bool verify_checksums) {
  golden::io::ReadOptions read;
  read.verify_checksums = verify_checksums;
  read.sample_period_s = config.belt.sample_period_s;
  read.capsule_timer_hz = config.capsule.timer_hz;
  const golden::RunData run = golden::io::read_run_directory(run_dir, read);
  model::Trace trace = run_fixed(run, config, method).trace;
  trace.meta.emplace_back("scenario", run.scenario_name);
  trace.meta.emplace_back("seed", std::to_string(run.seed));
  return trace;
}

}  // namespace wf::host
