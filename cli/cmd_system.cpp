// `wcefuse system SCENARIO -o RUN_DIR [--latency-ms X] [--lossless] [--arith rtl|fixed] ...`: simulates the
// scenario's world, writes it as a run directory (as `wcefuse simulate`), then runs the timed system
// model on what the run directory holds (host/system, docs/system.md) and writes
// RUN_DIR/track_<method>_system.csv. Reading the written files back means the system sees exactly
// what `wcefuse localize` sees, so with zero latency its track equals `localize --arith rtl`'s.
#include "cli/command.hpp"
#include "cli/progress.hpp"
#include "cli/rtl_available.hpp"
#include "cli/run_input.hpp"
#include "golden/common/io/run_dir.hpp"
#include "golden/common/io/track_csv.hpp"
#include "golden/common/records/units.hpp"
#include "host/system/system_model.hpp"
#include "host/system/world.hpp"
#if WF_HAVE_RTL
#include "tb/cosim/rtl_host_chip.hpp"
#endif

#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

// libsystemc.so carries a main() that calls sc_main(), so every program linking it must define
// sc_main. wcefuse has its own main() (cli/main.cpp), which the linker prefers over the shared
// library's, so this one is never called: host::run_system starts the kernel itself with sc_start().
// (Running it through sc_elab_and_sim would need sc_main to reach the command's arguments through a
// global, and would leave a test that links the system model unable to run from its own sc_main.)
extern "C" int sc_main(int, char**) {
  std::fputs("wcefuse: sc_main is not an entry point of wcefuse\n", stderr);
  return 1;
}

namespace {

constexpr double kLongRunSamples = 100000.0;  // runs this long show progress even without a TTY
constexpr double kMaxLatencyMs = 1e6;         // --latency-ms range, as [system] fix_latency_ms

struct SystemArgs {
  std::string scenario;
  std::string output;
  std::optional<std::uint64_t> seed;
  std::optional<double> latency_ms;
  std::string method = "magnetofuse";
  // The verilated chip when the build has it, else the bit-accurate model (same tracks; the summary says which).
  std::string arith = WF_HAVE_RTL ? "rtl" : "fixed";
  std::string config;
  std::string calibration;
  bool lossless = false;
  bool force = false;
  bool quiet = false;
  bool any_device = false;
};

/// The chip of the run: the verilated RTL or the bit-accurate model.
wf::host::ChipMaker chip_for(const std::string& arith) {
  if (arith == "fixed") return {};
#if WF_HAVE_RTL
  return wf::tb::rtl_chip_maker();
#else
  throw wf::cli::UserError(std::string("system --arith rtl: ") + wf::cli::kNoRtlMessage +
                           "; --arith fixed runs the bit-accurate model instead (its tracks are identical)");
#endif
}

void run_system_command(const SystemArgs& a) {
  const wf::golden::Config config = wf::cli::load_cli_config(a.config, a.calibration);
  wf::host::SystemSettings settings;
  try {
    settings.method = wf::host::parse_chip_method(a.method);
  } catch (const std::invalid_argument& e) {
    throw wf::cli::UserError(e.what());
  }
  settings.fix_latency_s = a.latency_ms.value_or(config.system.fix_latency_ms) * wf::golden::units::kSPerMs;
  const wf::host::ChipMaker chip = chip_for(a.arith);
  const bool tty = isatty(fileno(stderr)) != 0;

  wf::golden::RunData world;
  try {
    std::function<void(double)> sim_progress;
    if (!a.quiet && tty) sim_progress = wf::cli::make_progress("simulate", tty);
    world = wf::host::simulate_world(a.scenario, a.seed, a.lossless, sim_progress);
  } catch (const std::exception& e) {
    throw wf::cli::UserError(e.what());
  }
  // Before any file is written.
  wf::cli::check_calibration_device(config, world.device_seed, a.scenario, a.any_device);
  const double samples = static_cast<double>(world.belt.size());
  wf::golden::io::write_run_directory(a.output, world, {.force = a.force});
  const wf::golden::RunData run = wf::cli::read_cli_run(a.output, config, true);

  std::function<void(double)> progress;
  if (!a.quiet && (tty || samples >= kLongRunSamples)) progress = wf::cli::make_progress("system", tty);
  wf::host::SystemResult r;
  try {
    r = wf::host::run_system(run, config, settings, chip, progress);
  } catch (const std::invalid_argument& e) {
    throw wf::cli::UserError(e.what());
  }
  if (r.track.empty())
    throw wf::cli::UserError(fmt::format("the system gave no track rows on {} (no fix reached the chip)", a.scenario));
  const std::filesystem::path out = std::filesystem::path(a.output) / wf::golden::io::track_file_name(a.method, "system");
  wf::golden::io::write_track_csv(out, r.track);
  if (a.quiet) return;
  using wf::golden::units::kMsPerS;
  fmt::print("system '{}' ({} on the {} chip), fix latency {:.1f} ms: {} samples, {:.2f} s simulated\n",
             run.scenario_name, a.method, a.arith == "rtl" ? "verilated RTL" : "fixed-point model",
             settings.fix_latency_s * kMsPerS, run.belt.size(), r.sim_end_s);
  fmt::print("  RF link: {} frames, {} lost\n", r.frames_sent, r.frames_lost);
  fmt::print("  host: {} fixes ({:.1f} ms solver time each on this machine), {} reached the chip, mean delay {:.1f} ms\n",
             r.fixes, r.fixes > 0 ? r.solver_wall_s / static_cast<double>(r.fixes) * kMsPerS : 0.0,
             r.fixes_delivered, r.mean_fix_delay_s * kMsPerS);
  fmt::print("  wrote {} ({} rows)\n", out.string(), r.track.size());
}

void setup_system(CLI::App& app) {
  auto args = std::make_shared<SystemArgs>();
  auto* sub = app.add_subcommand(
      "system", "Run the timed system model (capsule, RF link, belt, host solver with fix latency, chip) on a scenario");
  sub->add_option("SCENARIO", args->scenario, "scenario TOML file (see docs/testbed.md)")->required();
  sub->add_option("-o,--output", args->output, "run directory to write (created if needed; must be empty)")
      ->required();
  sub->add_option("--latency-ms", args->latency_ms,
                  "time from a fix's last belt sample to its arrival at the chip, ms (default: [system] fix_latency_ms)")
      ->check(CLI::Range(0.0, kMaxLatencyMs));
  sub->add_flag("--lossless", args->lossless, "the RF link delivers every frame (the scenario's link loss set to zero)");
  sub->add_option("--method,-m", args->method, "magnetofuse or odometry-mag")
      ->check(CLI::IsMember({"magnetofuse", "odometry-mag"}));
  sub->add_option("--arith", args->arith,
                  "the chip: rtl (verilated wf_top; the default when built with it) or fixed (bit-accurate model)")
      ->check(CLI::IsMember({"rtl", "fixed"}));
  sub->add_option("--seed", args->seed, "random seed (default: [scenario] seed)");
  wf::cli::add_config_option(*sub, args->config);
  wf::cli::add_calibration_option(*sub, args->calibration);
  wf::cli::add_any_device_flag(*sub, args->any_device);
  sub->add_flag("--force", args->force, "replace a non-empty run directory");
  wf::cli::add_quiet_flag(*sub, args->quiet);
  sub->callback([args] { run_system_command(*args); });
}

}  // namespace

WF_CLI_COMMAND("system", setup_system);
