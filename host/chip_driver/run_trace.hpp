#pragma once
// The chip I/O record trace of a run directory: read the run, run one method on the fixed-point chip
// model through the chip driver, keep the trace with the run's provenance. The one implementation behind
// `wcefuse trace` and `wcefuse cosim RUN_DIR` (which makes the trace itself when the run has none).
#include "golden/common/config/config.hpp"
#include "host/chip_driver/chip_driver.hpp"
#include "model/record/trace_io.hpp"

#include <filesystem>
#include <string>

namespace wf::host {

/// Reads `run_dir` (sample periods from `config`; each file checked against meta.json unless
/// `verify_checksums` is false), runs `method` on the chip model and returns its trace with the scenario
/// name and seed added to the header. Throws std::invalid_argument for settings the chip does not
/// implement, and the run directory reader's errors for damaged files. `make_chip` makes the chip the
/// driver runs (empty: the fixed-point model; a chip that passes each record on as it is made lets a
/// caller co-simulate while the trace is being made).
model::Trace make_run_trace(const std::string& run_dir, const golden::Config& config, ChipMethod method,
                            bool verify_checksums = true, const ChipMaker& make_chip = {});

/// Reads a chip trace file (CSV, or hex when the name ends in .hex) of at most the trace size limit
/// (docs/files.md). Throws golden::io::FormatError naming the file and line for a bad record or a trace
/// with no records, golden::io::IoError when it cannot be read. The one reader of `cosim` and `vectors`.
model::Trace read_trace_file(const std::filesystem::path& file);

}  // namespace wf::host
