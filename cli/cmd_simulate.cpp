// `wcefuse simulate SCENARIO.toml -o RUN_DIR [--seed N]`: runs the simulated testbed and writes a run
// directory (truth.csv, belt.csv, capsule.csv, scenario.toml, meta.json).
#include "cli/command.hpp"
#include "cli/progress.hpp"
#include "golden/common/io/run_dir.hpp"
#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

namespace {

constexpr double kLongRunSamples = 100000.0;  // runs this long show progress even without a TTY

struct SimulateOptions {
  std::string scenario;
  std::string output;
  std::optional<std::uint64_t> seed;
  std::optional<std::uint64_t> device_seed;
  bool quiet = false;
  bool force = false;
};

void run_simulate(const SimulateOptions& o) {
  wf::golden::Scenario sc = wf::golden::load_scenario(o.scenario);
  if (o.device_seed) sc.info.device_seed = o.device_seed;
  const std::uint64_t seed = o.seed.value_or(sc.info.seed);
  const double samples = sc.info.duration_s * sc.info.sample_rate_hz;
  const bool tty = isatty(fileno(stderr)) != 0;
  wf::golden::ProgressFn progress;
  if (!o.quiet && (tty || samples >= kLongRunSamples)) progress = wf::cli::make_progress("simulate", tty);
  const wf::golden::RunData run = wf::golden::simulate(sc, seed, progress);
  wf::golden::io::write_run_directory(o.output, run, {.force = o.force});
  if (!o.quiet) {
    fmt::print("simulated '{}' (seed {}, device seed {}): {} samples -> {}\n", sc.info.name, seed, run.device_seed,
               run.truth.size(), o.output);
  }
}

void setup_simulate(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate", "Simulate a scenario on the virtual testbed and write a run directory");
  sub->add_option("SCENARIO", opts->scenario, "scenario TOML file (see docs/testbed.md)")->required();
  sub->add_option("-o,--output", opts->output, "run directory to write (created if needed; must be empty)")
      ->required();
  sub->add_flag("--force", opts->force, "replace a non-empty run directory (its old tracks and reports go)");
  sub->add_option("--seed", opts->seed, "random seed (default: [scenario] seed)");
  sub->add_option("--device-seed", opts->device_seed,
                  "seed of the devices' fixed errors: IMU, cameras, magnet mounting, belt (default: [scenario] "
                  "device_seed, else the run's seed)");
  wf::cli::add_quiet_flag(*sub, opts->quiet);
  sub->callback([opts] { run_simulate(*opts); });
}

}  // namespace

WF_CLI_COMMAND("simulate", setup_simulate);
