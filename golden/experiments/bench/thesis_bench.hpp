#pragma once
// The thesis's Method 2 experiments (thesis chapter 6, docs/results.md) on the simulated testbed: simulate
// each scenario, localize with every method (looked up in the localizer registry), compare with the
// lumen-frame truth through golden/experiments/eval, and tabulate next to the thesis's numbers. Used by
// `wcefuse bench thesis`.
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"
#include "golden/experiments/eval/evaluate.hpp"
#include "golden/testbed/cameras.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace wf::golden::fusion {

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

/// The three Method 2 columns every bench run has, in column order (registry method names, arith float).
inline const std::vector<std::string> kMethod2Columns = {"magnetic", "magnetofuse", "odometry-mag"};

/// What to run and where to write.
struct BenchOptions {
  std::string scenarios_dir = "golden/scenarios";  ///< scenario TOML files
  std::string out_dir = "out/bench";               ///< CSVs for the plots
  Config config;                                   ///< configuration of every method (thesis defaults)
  SimCalibration calibration;                      ///< simulator mismatch overlay
  /// Arithmetic of the chip methods ("float", "fixed" or "rtl", as registered); the host-only magnetic
  /// solver always runs in float.
  std::string arith = "float";
  /// More float localizers from the registry, one column each after kMethod2Columns (the caller
  /// registers them; the Method 2 ones the bench registers itself).
  std::vector<std::string> extra_methods;
  std::function<void(double, const std::string&)> progress;  ///< fraction done, current step
};

/// The table.
struct BenchResult {
  std::vector<std::string> methods;  ///< column order
  std::vector<BenchRow> rows;
  CameraSettings camera;             ///< the cameras of the track scenarios (the calibration leaves them as they are)
};

/// Runs every experiment. Throws on a missing scenario file or an unregistered extra method.
BenchResult run_thesis_bench(const BenchOptions& options);

/// The table as Markdown (docs/results.md), with a header explaining the setup.
std::string results_markdown(const BenchResult& result, const std::string& preamble);

/// The table as fixed-width text for the terminal.
std::string results_text(const BenchResult& result);

// ---- Table arithmetic: each row of the table is one of these over eval's statistics. ----

/// Lumen-frame error statistics of each method's track on one run, mm (eval::evaluate_track's `lumen`).
using MethodErrors = std::map<std::string, eval::ErrorStats>;

/// The lumen-frame errors of every track of `tracks` against `truth`, mm.
MethodErrors method_errors(const std::vector<TruthSample>& truth,
                           const std::map<std::string, std::vector<TrackSample>>& tracks);

/// `row` with "mean ± sd" of each method, mm, two decimals.
BenchRow mean_sd_row(BenchRow row, const MethodErrors& errors);

/// `row` with the mean of each method, mm, two decimals.
BenchRow mean_row(BenchRow row, const MethodErrors& errors);

/// `row` with each method's mean over every sample of every run (runs weighted by their matched samples), mm.
BenchRow pooled_mean_row(BenchRow row, const std::vector<MethodErrors>& runs);

/// `row` with each method's mean of the per-run means, mm, and in brackets its reduction against
/// `reference`'s: 100 (1 - mean / mean_reference), %.
BenchRow reduction_row(BenchRow row, const std::vector<MethodErrors>& runs, const std::string& reference);

/// Largest and net z offset of a track from its last position at or before `before_s`, over
/// before_s < t <= after_s, mm (NaN net when no sample precedes before_s).
struct ZShift {
  double peak_mm = 0.0;  ///< largest |z - z0|, mm
  double net_mm = 0.0;   ///< z - z0 at the last sample of the interval, mm
};

/// The z shift of `track` over (before_s, after_s].
ZShift z_shift(const std::vector<TrackSample>& track, double before_s, double after_s);

/// A number as the table writes it: two decimals, "n/a" when not finite.
std::string table_number(double v);

}  // namespace wf::golden::fusion
