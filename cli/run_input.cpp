// Settings and run-directory input shared by the subcommands.
#include "cli/run_input.hpp"

#include "cli/command.hpp"
#include "golden/common/config/load.hpp"
#include "golden/common/io/run_dir.hpp"

#include <fmt/core.h>

namespace wf::cli {

golden::Config load_cli_config(const std::string& config_path, const std::string& calibration_path) {
  try {
    return golden::load_config(config_path, calibration_path);
  } catch (const golden::ConfigError& e) {
    throw UserError(e.what());
  }
}

void print_integrity_note(const std::string& run_dir, bool verify) {
  if (const auto note = golden::io::run_integrity_note(run_dir, verify); !note.empty())
    fmt::print(stderr, "wcefuse: note: {}\n", note);
}

golden::RunData read_cli_run(const std::string& run_dir, const golden::Config& config, bool verify) {
  golden::io::ReadOptions read;
  read.sample_period_s = config.belt.sample_period_s;
  read.capsule_timer_hz = config.capsule.timer_hz;
  read.verify_checksums = verify;
  print_integrity_note(run_dir, verify);
  return golden::io::read_run_directory(run_dir, read);
}

std::optional<std::uint64_t> run_device_seed(const std::string& run_dir) {
  try {
    const golden::io::RunMeta meta = golden::io::read_run_meta(run_dir);
    if (meta.present) return meta.device_seed;
    return std::nullopt;
  } catch (const std::exception& e) {
    throw UserError(e.what());
  }
}

void check_calibration_device(const golden::Config& config, std::optional<std::uint64_t> run_device_seed,
                              const std::string& run, bool any_device) {
  const std::string why = golden::calibration_device_mismatch(config.calibration.device_seed, run_device_seed);
  if (why.empty()) return;
  if (!any_device) throw UserError(run + ": " + why + "; --any-device applies it anyway");
  fmt::print(stderr, "wcefuse: warning: {}: {} (applied anyway: --any-device)\n", run, why);
}

CLI::Option* add_any_device_flag(CLI::App& sub, bool& any_device) {
  return sub.add_flag("--any-device", any_device,
                      "Apply a calibration whose device seed is not the run's (default: refused), with a warning");
}

}  // namespace wf::cli
