// `wcefuse capture --port PATH -o RUN_DIR [--localize METHOD]`: records a live belt stream into a run
// directory, counting link errors and printing the position as samples arrive (host/link/capture.hpp).
#include "cli/command.hpp"
#include "host/link/capture.hpp"
#include "cli/localizers.hpp"
#include "golden/algorithms/localize/registry.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <iostream>

namespace {

std::atomic<bool> g_stop{false};

void on_signal(int /*sig*/) { g_stop.store(true); }

void setup_capture(CLI::App& app) {
  auto opts = std::make_shared<wf::fw::CaptureOptions>();
  auto localize = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("capture", "Record a live belt stream (serial port or pty) into a run directory");
  sub->add_option("--port", opts->port, "Serial device or pseudo-terminal")->required();
  sub->add_option("-o,--out", opts->out_dir, "Run directory to write (belt.csv, belt_ext.csv, capture.json)")
      ->required();
  sub->add_option("--baud", opts->baud, "Line rate, baud")->capture_default_str();
  sub->add_option("--localize", *localize, "Print this live estimator's position as samples arrive");
  sub->add_option("--cameras", opts->codec.cameras, "Cameras written to belt.csv")->capture_default_str();
  sub->add_option("--idle-timeout", opts->idle_timeout_s, "Stop after this many seconds without data (0: never)")
      ->capture_default_str();
  sub->add_option("--max-samples", opts->max_samples, "Stop after this many samples (0: no limit)")
      ->capture_default_str();
  sub->add_option("--print-every", opts->print_every, "Status line every N samples (0: never)")
      ->capture_default_str();
  sub->callback([opts, localize] {
    if (!localize->empty()) {
      wf::cli::register_all_localizers();
      const auto names = wf::golden::live_localizer_names();
      if (std::find(names.begin(), names.end(), *localize) == names.end()) {
        std::string known;
        for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
        throw wf::cli::UserError("--localize: unknown method '" + *localize + "' (known: " + known + ")");
      }
      opts->localize = *localize;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    try {
      const auto r = wf::fw::run_capture(*opts, std::cout, &g_stop);
      if (r.rows == 0) throw wf::cli::UserError("no belt samples received on " + opts->port);
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const wf::cli::UserError*>(&e)) throw;
      throw wf::cli::UserError(e.what());
    }
  });
}

}  // namespace

WF_CLI_COMMAND("capture", setup_capture);
