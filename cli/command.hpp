#pragma once
// Subcommand registry of the `wcefuse` tool: each cli/cmd_<name>.cpp registers itself, so adding a
// subcommand never edits a shared list.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace wf::cli {

/// Adds one subcommand (options and callback) to the top-level app.
using CommandSetup = std::function<void(CLI::App& app)>;

/// One registered subcommand, in the order the linker ran the static initializers.
struct CommandEntry {
  std::string name;
  CommandSetup setup;
};

/// All registered subcommands.
std::vector<CommandEntry>& registered_commands();

/// Registers a subcommand at static-initialization time.
struct CommandRegistration {
  CommandRegistration(std::string name, CommandSetup setup);
};

/// Adds `--config FILE`: TOML overrides of golden/common/config/thesis.toml (docs/config.md); the file must exist.
CLI::Option* add_config_option(CLI::App& sub, std::string& config, const std::string& note = "");
/// Adds `--calibration FILE`: a calibration file from `wcefuse calibrate`; the file must exist.
CLI::Option* add_calibration_option(CLI::App& sub, std::string& calibration);
/// Adds `--no-verify`: read a run even if its files differ from meta.json.
CLI::Option* add_no_verify_flag(CLI::App& sub, bool& no_verify);
/// Adds `-q,--quiet`: no progress bar and no summary.
CLI::Option* add_quiet_flag(CLI::App& sub, bool& quiet);

/// A user-facing failure: printed as "wcefuse: <message>" and exits with `exit_code`.
struct UserError : std::runtime_error {
  explicit UserError(const std::string& message, int exit_code = 1)
      : std::runtime_error(message), code(exit_code) {}
  int code;
};

}  // namespace wf::cli

#define WF_CLI_CONCAT2(a, b) a##b
#define WF_CLI_CONCAT(a, b) WF_CLI_CONCAT2(a, b)
/// WF_CLI_COMMAND("name", setup_function): register a subcommand from its own file.
#define WF_CLI_COMMAND(name, setup) \
  static const ::wf::cli::CommandRegistration WF_CLI_CONCAT(wf_cli_registration_, __LINE__){name, setup}
