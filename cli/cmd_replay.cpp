// `wcefuse replay RUN_DIR --port PATH [--speed X]`: sends a run's belt.csv as the belt's live stream
// (host/link/capture.hpp), e.g. into a pty that `wcefuse capture` reads.
#include "cli/command.hpp"
#include "host/link/capture.hpp"

#include <iostream>

namespace {

void setup_replay(CLI::App& app) {
  auto opts = std::make_shared<wf::fw::ReplayOptions>();
  auto* sub = app.add_subcommand("replay", "Send a run directory's belt.csv as a live belt stream");
  sub->add_option("run_dir", opts->run_dir, "Run directory holding belt.csv")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--port", opts->port, "Serial device or pseudo-terminal to write")->required();
  sub->add_option("--baud", opts->baud, "Line rate, baud")->capture_default_str();
  sub->add_option("--speed", opts->speed, "Playback speed: 1 real time, 0 as fast as possible")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--max-gap", opts->max_gap_s, "A longer step between sample times is sent after this long, s")
      ->capture_default_str();
  sub->add_flag("--no-verify", [opts](std::int64_t) { opts->verify = false; },
                "Send belt.csv even if it differs from meta.json");
  sub->callback([opts] {
    try {
      wf::fw::run_replay(*opts, std::cout);
    } catch (const std::runtime_error& e) {
      throw wf::cli::UserError(e.what());
    }
  });
}

}  // namespace

WF_CLI_COMMAND("replay", setup_replay);
