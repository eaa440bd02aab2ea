// `wcefuse bench thesis [-o OUT] [--seeds N] [--runner local|slurm|inline] [--jobs J] [--fit FILE | --no-fit]
// [--results docs/results.md] [--no-plots]`: runs the thesis's experiments on the simulated testbed
// (simulate, localize with every method, compare with truth) over N seeds, prints one table against the
// thesis's values, writes OUT/results.json, docs/results.md and plots. Each seed is one job of this same
// program on the sweep's runners (host/sweep/runner.hpp; docs/sweep.md, "The bench on the runners"),
// writing OUT/seeds/<index>.json; the merge computes the table. `wcefuse bench fit`: fits the testbed's
// error parameters to the fit set.
#include "cli/command.hpp"
#include "cli/localizers.hpp"
#include "cli/rtl_available.hpp"
#include "golden/common/records/units.hpp"
#include "golden/common/io/atomic_file.hpp"
#include "golden/experiments/bench/testbed_fit.hpp"
#include "golden/experiments/bench/thesis_bench.hpp"
#include "golden/common/io/sha256.hpp"
#include "host/sweep/manifest.hpp"
#include "host/sweep/runner.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <sstream>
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
  std::string fit = wf::golden::fusion::kDefaultTestbedFit;
  int seeds = 1;
  std::string runner = "local";  // where the seed jobs run: local (GNU parallel), slurm, inline (this process)
  int jobs = 0;                  // seed jobs at once with the local runner (0: one per core)
  bool one_device = false;       // every seed on the scenarios' own devices (default: seed k on new ones)
  bool no_fit = false;
  bool no_plots = false;
  int seed_job = -1;             // internal: run only this seed index and write OUT/seeds/<index>.json
  std::string inputs_sha256;     // internal: the seed job's inputs hash, computed once by the bench
};

namespace fs = std::filesystem;

/// The seed file of seed index `k` in the output folder.
fs::path seed_file(const std::string& out, int k) { return fs::path(out) / "seeds" / (std::to_string(k) + ".json"); }

/// The seed file's bytes; "" when it does not exist yet (the seed has not run).
std::string seed_text(const fs::path& file) { return fs::exists(file) ? wf::host::read_text_file(file) : std::string(); }

struct FitCliOptions {
  std::string priors = "golden/experiments/bench/testbed_priors.toml";
  std::string out = wf::golden::fusion::kDefaultTestbedFit;
  std::string scenarios = "golden/scenarios";
  int seeds = 10;  // the same seeds as `bench thesis --seeds 10`, so the fit rows there are what was fitted
  int passes = 2;
};

constexpr double kPercent = wf::golden::units::kPercent;

std::string read_text(const std::string& path, const char* what) {
  std::ifstream f(path);
  if (!f) throw wf::cli::UserError(fmt::format("{}: cannot read {}", what, path));
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::function<void(double, const std::string&)> progress_bar(const char* title) {
  const bool tty = isatty(fileno(stderr)) != 0;
  return [tty, title](double f, const std::string& what) {
    const int filled = static_cast<int>(f * kBarWidth);
    fmt::print(stderr, "{}{} [{:<{}}] {:3d}% {:<32}{}", tty ? "\r" : "", title,
               std::string(static_cast<std::size_t>(filled), '#'), kBarWidth, static_cast<int>(f * kPercent), what,
               tty && f < 1.0 ? "" : "\n");
  };
}

// The header of docs/results.md. The testbed's parameters are quoted from the overlay the bench applied,
// so the prose cannot drift from the simulation.
std::string preamble(const BenchOptions& o, const std::string& overlay, double seconds) {
  std::string fit;
  if (o.no_fit) {
    fit = "Testbed: the scenario files as they are (`--no-fit`).\n";
  } else {
    fit = fmt::format("**Fit set and how it was fitted.** Testbed error parameters: `{}`, applied on top of every\n"
                      "scenario. It was written by `wcefuse bench fit` (rerun: that one command, 13 to 16 minutes on this machine): a\n"
                      "coordinate-wise grid search, each parameter over a grid bounded by what it can physically be\n"
                      "(docs/testbed.md, \"Error mechanisms\"), minimizing the sum over the fit set of\n"
                      "((ours − thesis) / tolerance)², tolerance = the thesis's own sd where it gives one, else 15 % of its value.\n"
                      "The fit set: stationary 60 s magnetic mean and sd (Fig 6.4), Table 6.1 magnetic at 0.5 and 7 cm/s,\n"
                      "Method 1 lines at 15 and 60 cm (Fig 4.4), odometry (odometry-mag) on the four tracks (Fig 6.6).\n"
                      "The file's header, verbatim (fitted values and the fit set at them):\n\n```\n",
                      o.fit);
    std::istringstream in(overlay);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind('#', 0) == 0) fit += line + "\n";
    }
    fit += "```\n";
  }
  return "# Results: the thesis's experiments on the simulated testbed\n\n"
         "Written by `wcefuse bench thesis" +
         (o.seeds > 1 ? fmt::format(" --seeds {}", o.seeds) : std::string()) +
         (o.one_device ? " --one-device" : "") +
         "` (cli/cmd_bench.cpp, golden/experiments/bench/thesis_bench.cpp); do not edit by hand.\n"
         "Every scenario of golden/scenarios is simulated with its own seed and the next ones (one run per seed),\n" +
         std::string(!o.one_device ? "each seed on new devices (device seed + seed index; Method 1 calibrated on\n"
                                         "calib_rotation of the same device),\n"
                                       : "each seed a repetition on the scenario's devices (`device_seed`: the bench's one "
                                         "capsule and belt,\ndocs/testbed.md; Method 1 calibrated on calib_rotation of that "
                                         "device),\n") +
         "localized with every method and compared with the lumen-frame truth, sample by sample\n"
         "(golden/experiments/eval). Method 2 methods run on the Method 2 capsule (magnet, one camera), Method 1\n"
         "(`odometry-imu`) on the Method 1 capsule (`[capsule] kind = \"method1\"`: no magnet, four cameras, a\n"
         "usable magnetometer). Each cell is the mean over the seeds and the half-width of its 95 % interval\n"
         "(Student's t). The same rows are in `results.json` of the output folder.\n" +
         (o.runner == "inline"
              ? std::string("The seeds ran one after the other in one process (`--runner inline`).\n\n")
              : fmt::format("Each seed ran as one job through the {} runner (`--runner {}`; docs/sweep.md, \"The bench on the\n"
                            "runners\"), its rows merged in seed order: the numbers do not depend on the runner.\n\n",
                            o.runner == "slurm" ? "Slurm" : "local (GNU parallel)", o.runner)) +
         fit +
         "\n**Fit set and predictions.** The rows under \"Fit set\" are the only numbers the parameters were\n"
         "chosen for; every other row is a prediction, compared with the thesis and never tuned to\n"
         "(docs/testbed.md, \"What the fit leaves unexplained\", discusses the ones that disagree).\n"
         "Metrics: `error_mean_mm`, `error_sd_mm` (lumen-frame position error over the run, mm), `reduction_pct`\n"
         "(100·(1 − error / magnetic error), %), `distance_error_pct` (final error / net distance, %).\n"
         "α: every MagnetOFuse row uses the default dynamic α of Fig 5.12's listing, 0.01–0.1 ([fusion] in\n"
         "golden/common/config/thesis.toml; why: docs/fusion.md, \"Which α\"); the thesis text's 0.001–0.2 runs as\n"
         "`alpha_dynamic_0.001-0.2`, and both ranges' ends as fixed α (`alpha_fixed_*`), on tracks_3d_1.\n\n" +
         fmt::format("Bench time: {:.0f} s on this machine for {} seed(s).\n\n", seconds, o.seeds) +
         "Plots (PNG, `scripts/plot/thesis_plots.py`): thesis_fig6_5_tracks.png, thesis_fig6_4_stationary.png,\n"
         "thesis_table6_1_speed.png, thesis_fig6_1_alpha.png, thesis_fig4_4_method1.png in the output folder\n"
         "(default out/bench/).\n";
}

// One seed job (`--seed-job K`, what every runner starts): seed index K alone, its rows to OUT/seeds/K.json.
void run_seed_job(const BenchOptions& o, wf::golden::fusion::BenchOptions b) {
  const fs::path file = seed_file(o.out, o.seed_job);
  // Done meanwhile (a requeued task, another bench on the same folder): a finished seed is not run again.
  if (wf::golden::fusion::read_seed_rows(seed_text(file), o.seed_job, o.inputs_sha256)) return;
  b.first_seed = o.seed_job;
  b.seeds = 1;
  const wf::golden::fusion::BenchResult part = wf::golden::fusion::run_bench_seeds(b);
  fs::create_directories(file.parent_path());
  wf::golden::io::write_file_atomic(file, wf::golden::fusion::seed_rows_json(part, o.seed_job, o.inputs_sha256));
}

// The seeds as jobs of this program on the sweep's local or Slurm runner, then the merge of their files.
wf::golden::fusion::BenchResult run_seed_jobs(const BenchOptions& o, const wf::golden::fusion::BenchOptions& b) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  // Also loads every scenario the bench reads: a missing or damaged one is named before any job starts.
  const std::string inputs = wf::golden::fusion::bench_inputs_sha256(b, wf::golden::io::sha256_file(self));
  const auto done = [&](int k) {
    return wf::golden::fusion::read_seed_rows(seed_text(seed_file(o.out, k)), k, inputs);
  };
  std::vector<wf::host::PointJob> jobs;
  for (int k = 0; k < o.seeds; ++k) {
    if (!done(k)) jobs.push_back({self, std::to_string(k)});
  }
  const fs::path out = fs::absolute(o.out);
  fmt::print(stderr, "bench thesis: {} seed(s), {} to run ({} runner), seed files in {}\n", o.seeds, jobs.size(),
             o.runner, (out / "seeds").string());
  wf::host::SweepRun run;
  run.exe = self;
  run.dir = out;
  run.jobs = o.jobs;
  run.progress = isatty(fileno(stderr)) != 0;
  run.command.args = {"bench", "thesis", "--seed-job", wf::host::kJobId, "--inputs-sha256", inputs,
                      "-o", out.string(), "--scenarios", fs::absolute(o.scenarios).string(), "--arith", o.arith};
  if (o.one_device) run.command.args.emplace_back("--one-device");
  if (o.no_fit) {
    run.command.args.emplace_back("--no-fit");
  } else {
    run.command.args.insert(run.command.args.end(), {"--fit", fs::absolute(o.fit).string()});
  }
  run.command.slurm_name = "wcefuse-bench";
  run.command.script = "bench.sbatch";
  run.command.title = "wcefuse bench thesis: one array task per seed (docs/sweep.md, \"The bench on the runners\"). "
                      "Written by `wcefuse bench thesis`.";
  fs::create_directories(out / "seeds");
  if (o.runner == "slurm") {
    wf::host::run_slurm(run, jobs);
  } else {
    wf::host::run_local(run, jobs);
  }
  std::vector<wf::golden::fusion::BenchResult> parts;
  std::string missing;
  for (int k = 0; k < o.seeds; ++k) {
    if (auto part = done(k)) {
      parts.push_back(std::move(*part));
    } else {
      missing += " " + seed_file(o.out, k).string();
    }
  }
  if (!missing.empty()) throw std::runtime_error("bench thesis: seeds without a complete result:" + missing);
  return wf::golden::fusion::merge_bench_seeds(b, parts);
}

void run_bench(const BenchOptions& o) {
  if (o.arith == "rtl" && !wf::cli::kHaveRtl)
    throw wf::cli::UserError(std::string("bench --arith rtl: ") + wf::cli::kNoRtlMessage);
  if (o.seeds < 1) throw wf::cli::UserError("bench thesis: --seeds must be at least 1");
  wf::golden::fusion::BenchOptions b;
  b.out_dir = o.out;
  b.scenarios_dir = o.scenarios;
  b.arith = o.arith;
  b.seeds = o.seeds;
  b.device_per_seed = !o.one_device;
  if (!o.no_fit) {
    b.overlay_text = read_text(o.fit, "bench thesis --fit");
    b.overlay_source = o.fit;
  }
  wf::cli::register_all_localizers();
  if (o.seed_job >= 0) {
    if (o.inputs_sha256.empty()) throw wf::cli::UserError("bench thesis --seed-job: needs --inputs-sha256");
    try {
      run_seed_job(o, b);
    } catch (const std::exception& e) {
      throw wf::cli::UserError(fmt::format("bench thesis, seed index {}: {}", o.seed_job, e.what()));
    }
    return;
  }
  wf::golden::fusion::BenchResult r;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (o.runner == "inline") {
      b.progress = progress_bar("bench thesis");
      r = wf::golden::fusion::run_thesis_bench(b);
    } else {
      r = run_seed_jobs(o, b);
    }
  } catch (const std::exception& e) {
    throw wf::cli::UserError(e.what());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("{}", wf::golden::fusion::results_text(r));
  fmt::print("bench time {:.1f} s ({} seed(s))\n", seconds, o.seeds);
  wf::golden::io::write_file_atomic(o.out + "/results.json", wf::golden::fusion::results_json(r));
  fmt::print("wrote {}/results.json\n", o.out);
  if (!o.results.empty()) {
    wf::golden::io::write_file_atomic(o.results,
                                      wf::golden::fusion::results_markdown(r, preamble(o, b.overlay_text, seconds)));
    fmt::print("wrote {}\n", o.results);
  }
  if (!o.no_plots) {
    const std::string python = std::ifstream("/usr/bin/python3").good() ? "/usr/bin/python3" : "python3";
    const std::string cmd = python + " scripts/plot/thesis_plots.py " + o.out;
    if (std::system(cmd.c_str()) != 0) fmt::print(stderr, "wcefuse: warning: plotting failed ({})\n", cmd);
    else fmt::print("plots in {}/\n", o.out);
  }
}

void run_fit(const FitCliOptions& o) {
  if (o.seeds < 1 || o.passes < 1) throw wf::cli::UserError("bench fit: --seeds and --passes must be at least 1");
  wf::golden::fusion::FitOptions f;
  f.bench.scenarios_dir = o.scenarios;
  f.bench.seeds = o.seeds;
  f.priors_text = read_text(o.priors, "bench fit --priors");
  f.priors_source = o.priors;
  f.passes = o.passes;
  wf::cli::register_all_localizers();
  f.progress = progress_bar("bench fit");
  wf::golden::fusion::FitResult r;
  try {
    r = wf::golden::fusion::fit_testbed(f);
  } catch (const std::exception& e) {
    throw wf::cli::UserError(e.what());
  }
  fmt::print("{}", r.overlay_toml);
  wf::golden::io::write_file_atomic(o.out, r.overlay_toml);
  fmt::print("wrote {} (loss {:.3f}, {} evaluations)\n", o.out, r.loss, r.evaluations);
}

void setup_bench(CLI::App& app) {
  auto opts = std::make_shared<BenchOptions>();
  auto* sub = app.add_subcommand("bench", "Reproduce the thesis's experiments and compare");
  sub->require_subcommand(1);
  auto* thesis = sub->add_subcommand("thesis", "the thesis's experiments (chapters 4 and 6): table, results.json, docs/results.md, plots");
  thesis->add_option("-o,--output", opts->out, "folder for results.json, the CSVs and plots")->capture_default_str();
  thesis->add_option("--results", opts->results, "Markdown results file ('' = none)")->capture_default_str();
  thesis->add_option("--scenarios", opts->scenarios, "scenario folder")->capture_default_str();
  thesis->add_option("--arith", opts->arith, "arithmetic of the chip methods (magnetofuse, odometry-mag, odometry-imu)")
      ->check(CLI::IsMember({"float", "fixed", "rtl"}))
      ->capture_default_str();
  thesis->add_option("--seeds", opts->seeds, "runs per scenario: its seed, +1, ... (mean and 95 % interval)")
      ->capture_default_str();
  thesis->add_option("--runner", opts->runner,
                     "where the seed jobs run: local (GNU parallel), slurm (an sbatch array), inline (this process)")
      ->check(CLI::IsMember({"local", "slurm", "inline"}))
      ->capture_default_str();
  thesis->add_option("--jobs", opts->jobs, "seed jobs at once with the local runner (default: one per core)")
      ->check(CLI::PositiveNumber);
  // Internal: the job every runner starts for one seed (docs/sweep.md); hidden from --help.
  thesis->add_option("--seed-job", opts->seed_job, "run only this seed index into OUT/seeds/<index>.json")
      ->check(CLI::NonNegativeNumber)
      ->group("");
  thesis->add_option("--inputs-sha256", opts->inputs_sha256, "the seed job's inputs hash")->group("");
  thesis->add_flag("--one-device", opts->one_device,
                   "every seed a repetition on the scenarios' own devices; default: seed k on new devices (device "
                   "seed + k), the population the testbed fit describes");
  thesis->add_option("--fit", opts->fit, "testbed error overlay written by `bench fit`")->capture_default_str();
  thesis->add_flag("--no-fit", opts->no_fit, "the scenario files' own error values, no overlay");
  thesis->add_flag("--no-plots", opts->no_plots, "skip the PNG plots");
  thesis->callback([opts] { run_bench(*opts); });

  auto fopts = std::make_shared<FitCliOptions>();
  auto* fit = sub->add_subcommand("fit", "fit the testbed's error parameters to the thesis's fit set (grid search)");
  fit->add_option("--priors", fopts->priors, "overlay with the mechanisms' physical priors")->capture_default_str();
  fit->add_option("-o,--output", fopts->out, "fitted overlay to write")->capture_default_str();
  fit->add_option("--scenarios", fopts->scenarios, "scenario folder")->capture_default_str();
  fit->add_option("--seeds", fopts->seeds, "seeds per evaluation")->capture_default_str();
  fit->add_option("--passes", fopts->passes, "coordinate sweeps over the parameters")->capture_default_str();
  fit->callback([fopts] { run_fit(*fopts); });
}

}  // namespace

WF_CLI_COMMAND("bench", setup_bench);
