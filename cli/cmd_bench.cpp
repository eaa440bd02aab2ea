// `wcefuse bench thesis [-o OUT] [--results docs/results.md] [--no-calibration] [--no-plots]`: runs the
// thesis's Method 2 experiments on the simulated testbed (simulate, localize with every method,
// compare with truth), prints one table against the thesis's values, writes docs/results.md and plots.
#include "cli/command.hpp"
#include "cli/localizers.hpp"
#include "cli/rtl_available.hpp"
#include "golden/common/records/units.hpp"
#include "golden/common/io/atomic_file.hpp"
#include "golden/experiments/bench/thesis_bench.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

namespace {

constexpr int kBarWidth = 30;  // characters of the progress bar

struct BenchOptions {
  std::string out = "out/bench";
  std::string results = "docs/results.md";
  std::string scenarios = "golden/scenarios";
  std::string arith = "float";
  bool no_calibration = false;
  bool no_plots = false;
};

constexpr double kPercent = wf::golden::units::kPercent;

// The header of docs/results.md. The calibration numbers are printed from the structs the bench
// applies, so the prose cannot drift from the simulation.
std::string preamble(const wf::golden::fusion::SimCalibration& cal, const wf::golden::CameraSettings& camera) {
  namespace u = wf::golden::units;
  const std::string calibration =
      cal.apply
          ? fmt::format("Simulator calibration (`SimCalibration`, applied on top of each scenario): belt\n"
                        "magnetometer placement error {:.3g} mm RMS per axis, field noise {:.3g} µT RMS (sensor + lab "
                        "environment),\ngain error {:.3g} %, axis misalignment {:.3g}°; ",
                        cal.belt_position_error_m * u::kMmPerM, cal.belt_noise_rms_T * u::kUtPerT,
                        cal.belt_gain_error * kPercent, cal.belt_misalignment_rad * u::kRadToDeg)
          : std::string("Simulator calibration: none (`--no-calibration`), the scenario files' own belt values; ");
  return "# Results: the thesis's Method 2 experiments on the simulated testbed\n\n"
         "Written by `wcefuse bench thesis` (cli/cmd_bench.cpp, golden/experiments/bench/thesis_bench.cpp); do not edit by hand.\n"
         "Every scenario of golden/scenarios is simulated with its seed, localized with every method in the belt\n"
         "frame and compared with the lumen-frame truth, sample by sample. Thesis values: the thesis column\n"
         "(each row names its figure or table).\n\n" +
         calibration +
         fmt::format("cameras as in the scenarios ({:.3g} % scale error, {:.3g} % slip).\n", camera.scale_error_rms * kPercent,
                     camera.slip_mean * kPercent) +
         "Chosen so that magnetic-only lands near 5.5 mm and odometry near 8.2 mm on the four tracks; the\n"
         "MagnetOFuse column is then a prediction. `--no-calibration` uses the scenario files' values.\n\n"
         "Plots (PNG, `scripts/plot/thesis_plots.py`): thesis_fig6_5_tracks.png, thesis_fig6_4_stationary.png,\n"
         "thesis_table6_1_speed.png, thesis_fig6_1_alpha.png in the output folder (default out/bench/).\n\n"
         "Reading the table: in the calibrated simulator the magnetic error is mostly a static bias from the\n"
         "belt's placement and gain errors, which a complementary filter cannot remove; MagnetOFuse removes the\n"
         "jitter (compare the sd at rest). odometry-mag starts at the first magnetic fix and keeps its bias. In\n"
         "the gut-motion row the lumen does not move, so any shift of the estimate is error (0 is ideal). One\n"
         "seed per scenario (its own); the seed-to-seed spread has not been measured.\n";
}

void run_bench(const BenchOptions& o) {
  if (o.arith == "rtl" && !wf::cli::kHaveRtl)
    throw wf::cli::UserError(std::string("bench --arith rtl: ") + wf::cli::kNoRtlMessage);
  wf::golden::fusion::BenchOptions b;
  b.out_dir = o.out;
  b.scenarios_dir = o.scenarios;
  b.calibration.apply = !o.no_calibration;
  b.arith = o.arith;
  wf::cli::register_all_localizers();
  const bool tty = isatty(fileno(stderr)) != 0;
  b.progress = [tty](double f, const std::string& what) {
    const int filled = static_cast<int>(f * kBarWidth);
    fmt::print(stderr, "{}bench thesis [{:<{}}] {:3d}% {:<24}{}", tty ? "\r" : "",
               std::string(static_cast<std::size_t>(filled), '#'), kBarWidth, static_cast<int>(f * kPercent), what,
               tty && f < 1.0 ? "" : "\n");
  };
  wf::golden::fusion::BenchResult r;
  try {
    r = wf::golden::fusion::run_thesis_bench(b);
  } catch (const std::exception& e) {
    throw wf::cli::UserError(e.what());
  }
  fmt::print("{}", wf::golden::fusion::results_text(r));
  if (!o.results.empty()) {
    wf::golden::io::write_file_atomic(o.results, wf::golden::fusion::results_markdown(r, preamble(b.calibration, r.camera)));
    fmt::print("wrote {}\n", o.results);
  }
  if (!o.no_plots) {
    const std::string python = std::ifstream("/usr/bin/python3").good() ? "/usr/bin/python3" : "python3";
    const std::string cmd = python + " scripts/plot/thesis_plots.py " + o.out;
    if (std::system(cmd.c_str()) != 0) fmt::print(stderr, "wcefuse: warning: plotting failed ({})\n", cmd);
    else fmt::print("plots in {}/\n", o.out);
  }
}

void setup_bench(CLI::App& app) {
  auto opts = std::make_shared<BenchOptions>();
  auto* sub = app.add_subcommand("bench", "Reproduce the thesis's experiments and compare");
  sub->require_subcommand(1);
  auto* thesis = sub->add_subcommand("thesis", "Method 2 experiments (thesis chapter 6): table, docs/results.md, plots");
  thesis->add_option("-o,--output", opts->out, "folder for the CSVs and plots")->capture_default_str();
  thesis->add_option("--results", opts->results, "Markdown results file ('' = none)")->capture_default_str();
  thesis->add_option("--scenarios", opts->scenarios, "scenario folder")->capture_default_str();
  thesis->add_option("--arith", opts->arith, "arithmetic of the chip methods (magnetofuse, odometry-mag)")
      ->check(CLI::IsMember({"float", "fixed", "rtl"}))
      ->capture_default_str();
  thesis->add_flag("--no-calibration", opts->no_calibration, "use the scenario files' mismatch values");
  thesis->add_flag("--no-plots", opts->no_plots, "skip the PNG plots");
  thesis->callback([opts] { run_bench(*opts); });
}

}  // namespace

WF_CLI_COMMAND("bench", setup_bench);
