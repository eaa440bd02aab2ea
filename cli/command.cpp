#include "cli/command.hpp"

#include <utility>

namespace wf::cli {

std::vector<CommandEntry>& registered_commands() {
  static std::vector<CommandEntry> commands;
  return commands;
}

CommandRegistration::CommandRegistration(std::string name, CommandSetup setup) {
  registered_commands().push_back({std::move(name), std::move(setup)});
}

CLI::Option* add_config_option(CLI::App& sub, std::string& config, const std::string& note) {
  return sub
      .add_option("--config", config,
                  "TOML overrides of golden/common/config/thesis.toml (docs/config.md)" + (note.empty() ? "" : "; " + note))
      ->check(CLI::ExistingFile);
}

CLI::Option* add_calibration_option(CLI::App& sub, std::string& calibration) {
  return sub.add_option("--calibration", calibration, "Calibration file from `wcefuse calibrate`")
      ->check(CLI::ExistingFile);
}

CLI::Option* add_no_verify_flag(CLI::App& sub, bool& no_verify) {
  return sub.add_flag("--no-verify", no_verify, "Read the run even if its files differ from meta.json");
}

CLI::Option* add_quiet_flag(CLI::App& sub, bool& quiet) {
  return sub.add_flag("-q,--quiet", quiet, "No progress bar and no summary");
}

}  // namespace wf::cli
