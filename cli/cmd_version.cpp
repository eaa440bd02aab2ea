// `wcefuse version`: prints the tool's version and the model version carried into traces and vectors.
#include "cli/command.hpp"

#include <fmt/core.h>

namespace {

void setup_version(CLI::App& app) {
  auto* sub = app.add_subcommand("version", "Print the wcefuse version");
  sub->callback([] { fmt::print("wcefuse {}\n", WF_VERSION); });
}

}  // namespace

WF_CLI_COMMAND("version", setup_version);
