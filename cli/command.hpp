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
