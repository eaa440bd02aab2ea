#pragma once
// What every subcommand that reads a run does first: load the settings, then read the run directory
// with them, checking it against its meta.json (docs/files.md, "Integrity").
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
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

/// The device seed of a run directory's devices (meta.json; runs written before device seeds: their seed),
/// none for a directory without meta.json (the thesis layout).
std::optional<std::uint64_t> run_device_seed(const std::string& run_dir);

/// Refuses (UserError) the loaded settings when their `[calibration] device_seed` (from --config or
/// --calibration) is another device than the run's, `run_device_seed` (golden's calibration_device_mismatch);
/// with `any_device` it warns on stderr and goes on. `run` names the run in the message.
void check_calibration_device(const golden::Config& config, std::optional<std::uint64_t> run_device_seed,
                              const std::string& run, bool any_device);

/// Adds `--any-device`: apply a calibration of another device than the run's, with a warning (docs/cli.md).
CLI::Option* add_any_device_flag(CLI::App& sub, bool& any_device);

}  // namespace wf::cli
