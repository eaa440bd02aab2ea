#pragma once
// What every subcommand that reads a run does first: load the settings, then read the run directory
// with them, checking it against its meta.json (docs/files.md, "Integrity").
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"

#include <string>

namespace wf::cli {

/// The configuration from --config and --calibration (either may be empty: the embedded defaults);
/// a bad file is a UserError naming the file, line and key.
golden::Config load_cli_config(const std::string& config_path, const std::string& calibration_path);

/// Prints the note about a run directory without meta.json (the thesis layout), if it is one.
void print_integrity_note(const std::string& run_dir, bool verify);

/// Reads the run directory at the configured belt period and capsule timer rate, verifying it against
/// meta.json when `verify` (after print_integrity_note).
golden::RunData read_cli_run(const std::string& run_dir, const golden::Config& config, bool verify);

}  // namespace wf::cli
