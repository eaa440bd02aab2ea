#pragma once
// A sweep's sign-off job (docs/sweep.md, "Sign-off"): one formats set through the gate-level flow
// (scripts/syn/signoff.sh, docs/silicon.md), its result file DIR/signoff/<hash>.json, and what the table
// joins to the set's rows (area, fmax, energy per sample, gate-level mismatches).
#include "host/sweep/manifest.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace wf::host {

/// What one sign-off measured (the figures of its signoff.json, docs/silicon.md).
struct SignoffResult {
  SignoffPoint point;                      ///< the job's set
  double ge = 0.0;                         ///< area, gate equivalents (NAND2X1)
  std::int64_t flops = 0;                  ///< flip-flops
  double fmax_mhz = 0.0;                   ///< fmax of the critical path, MHz
  std::optional<double> clock_mhz;         ///< the clock the chip needs (cycles per sample x sample rate), MHz
  std::optional<double> nj_per_sample;     ///< energy per sample on the first activity scenario, nJ
  std::optional<std::string> power_scenario;  ///< that scenario
  std::int64_t mismatches = 0;             ///< records where the netlist disagreed with the model
  std::int64_t records = 0;                ///< records compared at gate level
  std::string formats_pkg_sha256;          ///< SHA-256 of the formats package the flow read
};

/// The file of a sign-off's result: DIR/signoff/<hash>.json (its work folder is DIR/signoff/<hash>/).
std::filesystem::path signoff_file(const std::filesystem::path& dir, const SignoffPoint& s);

/// The result of a finished flow, read from its OUT/signoff.json (the text `report`, named `where` in
/// errors). Throws std::runtime_error when a figure is missing.
SignoffResult signoff_from_report(const SignoffPoint& s, const std::string& report, const std::string& where);

/// The result file's text (JSON; same result, same bytes).
std::string signoff_json(const SignoffResult& r);

/// Reads a sign-off's result file; nullopt when it is absent, unreadable or not a complete result of `s`.
std::optional<SignoffResult> read_signoff(const std::filesystem::path& file, const SignoffPoint& s);

/// Runs the sign-off job `s` (what `wcefuse sweep --point signoff-...` does): scripts/syn/signoff.sh of
/// `source_dir` into DIR/signoff/<hash>/ with WF_FORMATS_PKG = `pkg` and WCEFUSE = `exe` (the build of
/// the set), then writes the result file (temporary file and rename). A flow that stops on gate-level
/// mismatches still gives a result (area, fmax, the mismatch count; no energy). Throws
/// std::runtime_error when the flow fails otherwise.
SignoffResult run_signoff(const SweepManifest& manifest, const SignoffPoint& s, const std::filesystem::path& dir,
                          const std::filesystem::path& source_dir, const std::filesystem::path& exe,
                          const std::filesystem::path& pkg);

}  // namespace wf::host
