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
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wf::golden::fusion {

/// Whether a number of the bench was used to fit the testbed's error model or is a prediction.
enum class Role {
  kFit,         ///< in the fit set: `wcefuse bench fit` chose the testbed's parameters to match it
  kPrediction,  ///< everything else: reported as it comes out, never tuned to
};

/// "fit" / "prediction" (results.json's `role`).
std::string_view role_name(Role r);

/// One number of the bench: an experiment, a method, a metric, its value on every seed and their summary.
struct ResultRow {
  std::string experiment;     ///< results.json name: stationary_60s, tracks_mean, speed_5mm_s, m1_line_150mm, …
  std::string method;         ///< registry method: magnetic, magnetofuse, odometry-mag, odometry-imu
  std::string metric;         ///< error_mean_mm, error_sd_mm, reduction_pct, distance_error_pct
  std::string source;         ///< the thesis's figure or table, e.g. "Fig 6.4" (empty: none)
  double thesis = eval::kNaN; ///< the thesis's value in the metric's unit (NaN: the thesis gives none)
  Role role = Role::kPrediction;
  std::vector<double> values; ///< one per seed, in seed order
  eval::SeedSummary summary;  ///< mean and 95 % interval over the seeds (golden/experiments/eval)
};

/// The Method 2 columns (registry method names, arith float), in column order.
inline const std::vector<std::string> kMethod2Columns = {"magnetic", "magnetofuse", "odometry-mag"};
/// The Method 1 column: IMU heading × camera odometry, run on the Method 1 capsule scenarios.
inline const char* const kMethod1Column = "odometry-imu";

/// The testbed's fitted error parameters: a TOML overlay applied on top of every scenario
/// (golden/testbed/scenario.hpp `apply_scenario_overlay`), written by `wcefuse bench fit`.
inline const char* const kDefaultTestbedFit = "golden/experiments/bench/testbed_fit.toml";

/// What to run and where to write.
struct BenchOptions {
  std::string scenarios_dir = "golden/scenarios";  ///< scenario TOML files
  std::string out_dir = "out/bench";               ///< CSVs for the plots ("" = none)
  Config config;                                   ///< configuration of every method (thesis defaults)
  std::string overlay_text;                        ///< testbed overlay TOML ("" = the scenario files as they are)
  std::string overlay_source;                      ///< its file name, for errors
  int seeds = 1;                                   ///< seeds per scenario: its own seed, +1, … (≥ 1)
  int first_seed = 0;                              ///< index of the first seed run (run_bench_seeds): own seed + first_seed, …
  /// Seed k also draws new devices (the scenario's device seed + k): the spread over capsules and belts, the
  /// population golden/experiments/bench/testbed_fit.toml was fitted to (docs/testbed.md). Off: every seed is a
  /// repetition on the scenario's devices (the bench's one capsule and belt).
  bool device_per_seed = true;
  bool fit_set_only = false;                       ///< run only the experiments of the fit set (for `bench fit`)
  std::vector<std::string> only_scenarios;         ///< if not empty: skip every other scenario (for `bench fit`)
  std::vector<std::string> only_methods;           ///< if not empty: skip every other method (for `bench fit`)
  /// Arithmetic of the chip methods ("float", "fixed" or "rtl", as registered); the host-only magnetic
  /// solver always runs in float.
  std::string arith = "float";
  /// More float localizers from the registry, one column each after kMethod2Columns (the caller
  /// registers them; the Method 2 ones the bench registers itself).
  std::vector<std::string> extra_methods;
  std::function<void(double, const std::string&)> progress;  ///< fraction done, current step
};

/// The bench's numbers.
struct BenchResult {
  std::vector<std::string> methods;  ///< column order of the text table
  std::vector<ResultRow> rows;       ///< in the order the experiments ran
  int seeds = 1;
  CameraSettings camera;             ///< the cameras of the track scenarios (after the overlay)
};

/// Runs every experiment on every seed. Throws on a missing scenario file, a bad overlay or an
/// unregistered extra method.
BenchResult run_thesis_bench(const BenchOptions& options);

/// One part of a bench (a seed job, docs/sweep.md "The bench on the runners"): every experiment on the
/// seeds first_seed … first_seed + seeds − 1 only. Its rows carry their values (one per seed), no summary;
/// it writes the plots' track CSVs when it runs seed index 0 and no summary table.
BenchResult run_bench_seeds(const BenchOptions& options);

/// The bench from its parts, in seed order: each row's values concatenated, summarized with
/// eval::summarize_seeds, and the summary CSVs written to out_dir. merge_bench_seeds(o, {run_bench_seeds(o)})
/// is run_thesis_bench(o); parts run one seed at a time give the same result, value for value.
BenchResult merge_bench_seeds(const BenchOptions& options, const std::vector<BenchResult>& parts);

/// The names of the scenario files (under scenarios_dir, without ".toml") the bench may read.
std::vector<std::string> bench_scenarios(const BenchOptions& options);

/// SHA-256 (hex) of everything that decides a seed's rows besides its index: every scenario file the bench
/// reads (its bytes; each is loaded with the overlay, so a missing or damaged one throws here naming its
/// file), the overlay text, the arithmetic, the selection options and `program_sha256` (the program's own
/// bytes: the methods' configuration is compiled in).
std::string bench_inputs_sha256(const BenchOptions& options, const std::string& program_sha256);

/// One seed job's rows as JSON: experiment, method, metric and the values at full precision (non-finite
/// ones as "nan", "inf", "-inf"), with the seed index and `inputs_sha256`.
std::string seed_rows_json(const BenchResult& part, int seed_index, const std::string& inputs_sha256);

/// The rows of a seed file; nullopt when `text` is not a complete seed file of `seed_index` with the
/// same `inputs_sha256` (a half-written, damaged or stale file: the seed runs again).
std::optional<BenchResult> read_seed_rows(const std::string& text, int seed_index, const std::string& inputs_sha256);

/// The rows as results.json: a list of {"experiment", "method", "metric", "mean", "ci95", "thesis", "role"}
/// (NaN written as null), deterministic.
std::string results_json(const BenchResult& result);

/// The rows as a Markdown table (docs/results.md) after `preamble`: fit rows first, then the predictions.
std::string results_markdown(const BenchResult& result, const std::string& preamble);

/// The rows as fixed-width text for the terminal.
std::string results_text(const BenchResult& result);

/// The thesis's value, source and role of (experiment, method, metric); NaN / "" / prediction when the
/// thesis gives none. The one table of the thesis's numbers the bench compares with.
ResultRow thesis_reference(const std::string& experiment, const std::string& method, const std::string& metric);

/// A table row of text from the earlier one-seed table (kept for its arithmetic helpers below).
struct BenchRow {
  std::string experiment;                    ///< e.g. "tracks, mean error"
  std::string metric;                        ///< what the numbers are, with unit
  std::string thesis;                        ///< the thesis's value(s), as text
  std::map<std::string, std::string> value;  ///< per method column, formatted
};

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

/// Each method's mean over every sample of every run (runs weighted by their matched samples), mm; NaN
/// when no run has a matched sample of `method`.
double pooled_mean(const std::vector<MethodErrors>& runs, const std::string& method);

/// The mean of `method`'s per-run means, mm (every run must have the method).
double mean_of_means(const std::vector<MethodErrors>& runs, const std::string& method);

/// Error reduction against a reference: 100 (1 - error / reference), %.
double reduction_pct(double error, double reference);

/// Distance error of a Method 1 run: eval's final lumen error over the net truth displacement, %.
double distance_error_pct(const std::vector<TruthSample>& truth, const std::vector<TrackSample>& track);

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
