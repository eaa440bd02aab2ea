#pragma once
// One sweep point's job and its result file (DIR/points/<id>.json), and the merge of every point's
// result into the sweep's table (DIR/sweep.csv, DIR/sweep.json). docs/sweep.md.
#include "host/chip_driver/precision.hpp"
#include "host/sweep/manifest.hpp"
#include "host/sweep/signoff.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace wf::host {

/// What one point measured.
struct PointResult {
  SweepPoint point;               ///< the point's axes
  std::size_t samples = 0;        ///< capsule samples simulated (after max_samples)
  bool applies = false;           ///< false when the method needs a magnet the scenario's capsule lacks
  MethodPrecision precision;      ///< added error of the fixed model vs float (docs/precision.md)
};

/// The file of a point's result: DIR/points/<id>.json.
std::filesystem::path point_file(const std::filesystem::path& dir, const SweepPoint& p);

/// Runs one point in this program: simulates its scenario with its seed and measures its method.
/// Throws std::runtime_error when the point's formats set is not the one this program was compiled
/// with (a formats point runs from a build of its set).
PointResult run_point(const SweepManifest& manifest, const SweepPoint& p);

/// The point's result file text (JSON; same result, same bytes).
std::string point_json(const PointResult& r);

/// Reads a point's result file; nullopt when it is absent, unreadable, or not a complete result of `p`
/// (its id and axes must match).
std::optional<PointResult> read_point(const std::filesystem::path& file, const SweepPoint& p);

/// The merged table as CSV: one row per point sorted by formats, scenario, seed, method; fixed decimals.
/// Each row carries its formats set's sign-off from `signoffs` (area GE, fmax MHz, nJ per sample,
/// gate-level mismatches), or "-" when the set has none.
std::string sweep_csv(std::vector<PointResult> results, const std::vector<SignoffResult>& signoffs = {});
/// The same table as JSON (null where a row has no sign-off), with the sign-offs per set.
std::string sweep_json(std::vector<PointResult> results, const std::vector<SignoffResult>& signoffs = {});

}  // namespace wf::host
