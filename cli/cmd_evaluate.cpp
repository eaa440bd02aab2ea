// `wcefuse evaluate RUN_DIR [TRACK.csv ...] [--frame auto|lumen|belt] [--report FILE]`: error statistics of
// every track against the run's truth (docs/evaluation.md); a table on stdout and RUN_DIR/report.json.
#include "cli/command.hpp"
#include "cli/run_input.hpp"
#include "golden/experiments/eval/evaluate.hpp"
#include "golden/common/io/atomic_file.hpp"
#include "golden/common/io/format_error.hpp"
#include "golden/common/io/run_dir.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace {

struct EvaluateArgs {
  std::string run_dir;
  std::vector<std::string> tracks;
  std::string frame = "auto";
  std::string report;
  double tolerance_s = 0.0;
  double heading_after_s = 0.0;
  bool no_verify = false;
};

void run_evaluate(const EvaluateArgs& a) {
  namespace eval = wf::golden::eval;
  eval::EvalOptions options;
  options.time_tolerance_s = a.tolerance_s;
  options.heading_after_s = a.heading_after_s;
  options.verify = !a.no_verify;
  if (a.frame == "lumen") options.frame = eval::TrackFrame::kLumen;
  if (a.frame == "belt") options.frame = eval::TrackFrame::kBelt;
  std::vector<std::filesystem::path> tracks(a.tracks.begin(), a.tracks.end());
  if (tracks.empty() && eval::find_tracks(a.run_dir).empty()) {
    throw wf::cli::UserError(a.run_dir + ": no track_*.csv to evaluate (run `wcefuse localize` first)");
  }
  wf::cli::print_integrity_note(a.run_dir, options.verify);
  eval::RunReport report;
  try {
    report = eval::evaluate_run(a.run_dir, tracks, options);
  } catch (const wf::golden::io::FormatError& e) {
    throw wf::cli::UserError(e.what());
  } catch (const std::invalid_argument& e) {
    throw wf::cli::UserError(e.what());
  }
  fmt::print("{}", eval::format_table(report));
  const std::filesystem::path out =
      a.report.empty() ? std::filesystem::path(a.run_dir) / "report.json" : std::filesystem::path(a.report);
  wf::golden::io::write_file_atomic(out, eval::report_json(report));
  fmt::print("wrote {}\n", out.string());
}

void setup_evaluate(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  auto* sub = app.add_subcommand("evaluate", "Evaluate tracks against the truth of a run directory");
  sub->add_option("run_dir", args->run_dir, "Run directory with truth.csv")->required()->check(CLI::ExistingDirectory);
  sub->add_option("tracks", args->tracks, "Track files (default: every RUN_DIR/track_*.csv)")
      ->check(CLI::ExistingFile);
  sub->add_option("--frame", args->frame,
                  "Frame of the tracks: auto (lumen for odometry-imu, belt for the others), lumen, belt")
      ->check(CLI::IsMember({"auto", "lumen", "belt"}));
  sub->add_option("--report", args->report, "JSON report file (default RUN_DIR/report.json)");
  sub->add_option("--tolerance", args->tolerance_s,
                  "Largest track-truth time difference for a match, s (default half a truth sample period)");
  sub->add_option("--heading-after", args->heading_after_s,
                  "Heading statistics skip the first S seconds of each track (an AHRS start-up ramp; default 0)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--no-verify", args->no_verify, "Read truth.csv even if it differs from meta.json");
  sub->callback([args] { run_evaluate(*args); });
}

}  // namespace

WF_CLI_COMMAND("evaluate", setup_evaluate);
