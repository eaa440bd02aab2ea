#pragma once
// The thesis's Method 2 experiments (thesis chapter 6, docs/results.md) on the simulated testbed: simulate
// each scenario, localize with every method, compare with the lumen-frame truth, and tabulate next to
// the thesis's numbers. Used by `wcefuse bench thesis`.
#include "golden/common/records/samples.hpp"
#include "golden/algorithms/fusion/methods.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace wf::golden::fusion {

/// A further localizer to run on every Method 2 scenario (e.g. Method 1 from the registry).
struct ExtraMethod {
  std::string name;  ///< column name
  std::function<std::vector<TrackSample>(const RunData&)> run;
};

/// One line of the results table.
struct BenchRow {
  std::string experiment;                 ///< e.g. "tracks, mean error"
  std::string metric;                     ///< what the numbers are, with unit
  std::string thesis;                     ///< the thesis's value(s), as text
  std::map<std::string, std::string> value;  ///< per method column, formatted
};

/// The simulator's mismatch parameters chosen once so that magnetic-only lands near the
/// thesis's 5.5 mm and odometry near 8.2 mm on the four tracks; applied on top of every scenario file.
/// Calibrated on tracks_3d_1..4 with seed 1: magnetic 5.36 mm, odometry-mag 8.60 mm (scenario
/// defaults: 1.59 / 3.36 mm). See docs/results.md.
struct SimCalibration {
  bool apply = true;                     ///< false: the scenario files' own values
  double belt_position_error_m = 0.004;  ///< RMS per axis of each magnetometer's placement error, m (default 1 mm)
  double belt_noise_rms_T = 20e-6;       ///< RMS field noise per axis, T: sensor + lab environment (default 0.32 uT)
  double belt_gain_error = 0.02;         ///< RMS relative gain error per axis (default 1 %)
  double belt_misalignment_rad = 0.0349; ///< RMS axis misalignment, rad (2 deg; default 1 deg)
};

/// What to run and where to write.
struct BenchOptions {
  std::string scenarios_dir = "golden/scenarios";  ///< scenario TOML files
  std::string out_dir = "out/bench";               ///< CSVs for the plots
  Method2Settings settings;                        ///< configuration of Method 2
  SimCalibration calibration;                      ///< simulator mismatch overlay
  std::vector<ExtraMethod> extra;                  ///< more methods (columns)
  std::function<void(double, const std::string&)> progress;  ///< fraction done, current step
};

/// The table.
struct BenchResult {
  std::vector<std::string> methods;  ///< column order
  std::vector<BenchRow> rows;
};

/// Runs every experiment. Throws on a missing scenario file.
BenchResult run_thesis_bench(const BenchOptions& options);

/// The table as Markdown (docs/results.md), with a header explaining the setup.
std::string results_markdown(const BenchResult& result, const std::string& preamble);

/// The table as fixed-width text for the terminal.
std::string results_text(const BenchResult& result);

/// Mean and standard deviation of |estimate - lumen truth| over a track, mm (time-matched by sample).
struct ErrorStats {
  double mean_mm = 0.0;
  double sd_mm = 0.0;
  double max_mm = 0.0;
  int n = 0;
};
/// Errors of `track` against `run`'s lumen truth for samples with t >= t_from_s.
ErrorStats track_error(const std::vector<TrackSample>& track, const RunData& run, double t_from_s = 0.0);

}  // namespace wf::golden::fusion
