#pragma once
// The testbed's error model fitted to the thesis's fit set (docs/results.md, "Fit set"): a coordinate-wise
// grid search over the few parameters of the error mechanisms (docs/testbed.md, "Error mechanisms") that
// the thesis's numbers do not pin down physically. Used by `wcefuse bench fit`; its result is the overlay
// TOML golden/experiments/bench/testbed_fit.toml that `wcefuse bench thesis` applies to every scenario.
#include "golden/experiments/bench/thesis_bench.hpp"

#include <functional>
#include <string>
#include <vector>

namespace wf::golden::fusion {

/// One fitted parameter: an overlay key, its grid, and what to run to judge it.
struct FitParameter {
  std::string table;                   ///< overlay table, e.g. "sensors.belt"
  std::string key;                     ///< key in it, with its unit in the name (scenario schema)
  std::vector<double> grid;            ///< candidate values, in the key's unit
  std::vector<std::string> scenarios;  ///< the fit-set scenarios the parameter acts on
  std::vector<std::string> methods;    ///< the methods whose fit rows it acts on
};

/// The parameters `bench fit` searches, in search order (grids and reasons: docs/results.md, "Fit set").
std::vector<FitParameter> default_fit_parameters();

/// What the fit runs.
struct FitOptions {
  BenchOptions bench;         ///< scenarios folder, configuration, seeds per evaluation (overlay: ignored)
  std::string priors_text;    ///< overlay TOML with the mechanisms' physical priors (testbed_priors.toml)
  std::string priors_source;  ///< its file name, for errors
  int passes = 2;             ///< sweeps over all parameters
  std::vector<FitParameter> parameters = default_fit_parameters();
  std::function<void(double, const std::string&)> progress;  ///< fraction done, current step
};

/// The outcome.
struct FitResult {
  std::string overlay_toml;                          ///< priors + fitted values, with a header (testbed_fit.toml)
  std::vector<std::pair<std::string, double>> fitted;  ///< "table.key" -> value, in search order
  BenchResult fit_rows;                              ///< the fit set at the fitted values
  double loss = 0.0;                                 ///< sum of squared normalized misfits at the fitted values
  int evaluations = 0;                               ///< bench evaluations the search made
};

/// How far a fit row may be from the thesis: its sd where the thesis gives one (stationary magnetic
/// mean: 0.86 mm), else 15 % of the value (the fit's goal), in the metric's unit.
double fit_tolerance(const ResultRow& row);

/// Sum over the fit rows of ((mean - thesis) / fit_tolerance)^2.
double fit_loss(const std::vector<ResultRow>& rows);

/// Runs the search. Throws on a bad priors file or a missing scenario.
FitResult fit_testbed(const FitOptions& options);

}  // namespace wf::golden::fusion
