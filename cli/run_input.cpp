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

}  // namespace wf::cli
