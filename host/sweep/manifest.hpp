#pragma once
// A sweep manifest (docs/sweep.md): the axes of a word-length / precision sweep — formats sets,
// scenarios, seeds, chip methods — and what to measure per point. Their cross product is the list of
// points; each point is one independent job with an id derived from its content.
#include "model/formats/formats.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wf::host {

/// The name of the base formats set on the formats axis: the compiled chip's (model/formats/formats.def),
/// or the manifest's [sweep] base when it names one.
inline constexpr const char* kChipFormats = "chip";
/// Measure: fixed vs float on the same inputs, per point (docs/precision.md).
inline constexpr const char* kMeasureAddedError = "added_error";
/// Measure: the gate-level sign-off (scripts/syn/signoff.sh), one job per formats set (docs/sweep.md).
inline constexpr const char* kMeasureSignoff = "signoff";

/// One formats set of the formats axis.
struct FormatsSet {
  std::string name;                         ///< "chip" or the manifest's [formats.NAME]
  std::vector<model::FormatInfo> formats;   ///< every format of formats.def, the base's then the set's overrides applied
  std::string sha256;                       ///< hash of the set's widths, modes and knobs (formats_set_sha256)
  std::vector<model::KnobInfo> knobs;       ///< every knob of formats.def, overrides applied
};

/// A manifest as read: every axis resolved (scenario paths absolute, seeds per scenario known).
struct SweepManifest {
  std::string file;                          ///< the manifest's path, as given
  std::string base_file;                     ///< [sweep] base, absolute; empty: the sets start from the chip's
  std::string sets_file;                     ///< [sweep] sets_from, absolute: the manifest the sets are from
  std::vector<FormatsSet> formats_sets;      ///< [sweep] formats, default {"chip"}
  std::vector<std::string> scenario_files;   ///< [sweep] scenarios, as absolute paths
  std::vector<std::uint64_t> seeds;          ///< [sweep] seeds; empty: each scenario's own seed
  std::vector<std::string> methods;          ///< [sweep] methods, default all three chip methods
  std::vector<std::string> measures;         ///< [sweep] measure, default {"added_error"}
  std::size_t max_samples = 0;               ///< [sweep] max_samples: samples kept per scenario (0: all)
  std::size_t max_solver_samples = 0;        ///< [sweep] max_solver_samples (docs/precision.md), set on read
  /// [sweep] signoff_activity: the sign-off's activity scenarios (names); empty: scripts/syn/signoff.toml's
  std::vector<std::string> signoff_activity;
};

/// True when the manifest measures `measure` (kMeasureAddedError, kMeasureSignoff).
bool measures(const SweepManifest& manifest, std::string_view measure);

/// One point of the sweep: one formats set, one scenario, one seed, one method.
struct SweepPoint {
  std::string id;              ///< stable id: readable axes plus a hash of the point's content
  std::string formats;         ///< formats set name
  std::string formats_sha256;  ///< that set's hash
  std::string scenario;        ///< scenario name (file stem)
  std::string scenario_file;   ///< absolute path of the scenario TOML
  std::uint64_t seed = 0;      ///< simulation seed
  std::string method;          ///< odometry-imu, odometry-mag or magnetofuse
};

/// Reads a manifest strictly: unknown keys, bad values, unknown scenarios, formats sets or methods are
/// ScenarioError naming FILE:LINE and the key. Scenario names are looked up in `scenarios_dir`; paths
/// (with a '/' or ending in .toml) are relative to the manifest's folder.
SweepManifest read_manifest(const std::string& file, const std::string& scenarios_dir = "golden/scenarios");

/// The manifest with its formats axis narrowed to `names`, in that order (`wcefuse sweep --sets`): a point's and
/// a sign-off's id do not depend on the other sets (docs/sweep.md, "Points"), so the narrowed sweep's results
/// are the whole manifest's. ScenarioError naming the manifest when a name is not on its formats axis or is
/// given twice.
SweepManifest with_sets(SweepManifest manifest, const std::vector<std::string>& names);

/// One sign-off job: one formats set through scripts/syn/signoff.sh (docs/sweep.md, "Sign-off").
struct SignoffPoint {
  std::string id;              ///< "signoff-SET-HASH"
  std::string formats;         ///< formats set name
  std::string formats_sha256;  ///< that set's hash
  std::string hash;            ///< hash of the set and the sign-off's settings in the manifest (its file name)
};

/// The cross product formats × scenarios × seeds × methods, in manifest order.
std::vector<SweepPoint> sweep_points(const SweepManifest& manifest);

/// One sign-off job per distinct formats set, in manifest order; empty unless the manifest measures
/// kMeasureSignoff.
std::vector<SignoffPoint> signoff_points(const SweepManifest& manifest);

/// The bytes of a file; ScenarioError naming it when it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

/// SHA-256 (hex) of a formats set's names, widths, integer bits, signedness and modes, and its knobs' values.
std::string formats_set_sha256(const std::vector<model::FormatInfo>& set, const std::vector<model::KnobInfo>& knobs);

/// True when `set` (formats and knobs) is the formats set this program was compiled with.
bool is_compiled_set(const FormatsSet& set);

}  // namespace wf::host
