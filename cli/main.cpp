// wcefuse: the host tool. Thin: parses arguments and calls the libraries.
#include "cli/command.hpp"
#include "golden/testbed/scenario_error.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  CLI::App app{"wcefuse: capsule endoscope localization reference design (simulate, localize, "
               "evaluate, co-simulate)",
               "wcefuse"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(WF_VERSION));

  auto& commands = wf::cli::registered_commands();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& command : commands) command.setup(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const wf::cli::UserError& e) {
    fmt::print(stderr, "wcefuse: {}\n", e.what());
    return e.code;
  } catch (const wf::golden::ScenarioError& e) {  // a bad input file: its message names file, line and key
    fmt::print(stderr, "wcefuse: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "wcefuse: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
