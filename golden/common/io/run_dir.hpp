#pragma once
// A run directory: truth.csv, belt.csv, belt_ext.csv, capsule.csv, capsule_ext.csv,
// scenario.toml and meta.json. docs/files.md describes every file.
#include "golden/common/records/samples.hpp"
#include "golden/common/io/read_options.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wf::golden::io {

/// How write_run_directory treats a directory that already holds files.
struct RunWriteOptions {
  bool force = false;  ///< replace a non-empty directory; everything in it (old tracks, reports) goes
};

/// Writes every file of the run, then meta.json (sizes and SHA-256 of every file), into a staging
/// directory beside `dir`, and only then puts it at `dir` (rename, or atomic exchange with force): a
/// reader sees the old run or the complete new one. Refuses a non-empty `dir` without force (IoError).
/// Deterministic: the same RunData gives the same bytes on any machine and locale.
void write_run_directory(const std::filesystem::path& dir, const RunData& run, const RunWriteOptions& options = {});

/// Writes the run's files and then meta.json straight into an existing directory (each file atomically,
/// the set of files not): what write_run_directory does inside its staging directory.
void write_run_files(const std::filesystem::path& dir, const RunData& run);

/// Reads whatever the directory holds: a missing file leaves its part empty, so a directory with only a
/// thesis-layout belt.csv or capsule.csv works. meta.json, when present, overrides options' sample period,
/// timer rate and IMU scale, and (options.verify_checksums) every file read must match its size and
/// SHA-256 there. Throws FormatError on a malformed file, IntegrityError on a mismatch, IoError when a
/// file cannot be read.
RunData read_run_directory(const std::filesystem::path& dir, const ReadOptions& options = {});

/// What meta.json says about a run (the scalar part only; no sample is read).
struct RunMeta {
  bool present = false;            ///< false: no meta.json, the other fields are the given defaults
  std::string version;             ///< wcefuse version that wrote the run
  std::string scenario;            ///< scenario name
  std::uint64_t seed = 0;          ///< simulation seed
  std::uint64_t device_seed = 0;   ///< seed of the devices' fixed errors (= seed in runs that do not record it)
  double sample_period_s = 0.02;   ///< s
  double capsule_timer_hz = 1000;  ///< Hz
  ImuScale imu_scale{};            ///< SI per LSB
};

/// Reads dir/meta.json (defaults from options when it is absent); throws FormatError when it is malformed.
RunMeta read_run_meta(const std::filesystem::path& dir, const ReadOptions& options = {});

/// Checks the named files of dir against dir/meta.json (which must exist): a listed file must be present
/// with the listed size and SHA-256, an unlisted one absent. Returns one "<path>: <what>" per problem.
std::vector<std::string> verify_run_files(const std::filesystem::path& dir, const std::vector<std::string>& names);

/// verify_run_files, throwing IntegrityError with the first problem (and how many more) when any.
void check_run_files(const std::filesystem::path& dir, const std::vector<std::string>& names);

/// Checks every file listed in dir/meta.json and every known data file; one message per problem.
std::vector<std::string> verify_run_directory(const std::filesystem::path& dir);

/// What a user should be told about the integrity of a run directory being read: that it has no
/// meta.json (thesis layout) or that checking was turned off; empty when the files are checked.
std::string run_integrity_note(const std::filesystem::path& dir, bool verify);

/// The version string written into meta.json.
std::string io_version();

}  // namespace wf::golden::io
