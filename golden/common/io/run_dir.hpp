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

/// Creates dir if needed and writes every file of the run, then meta.json with their SHA-256 checksums.
/// Deterministic: the same RunData gives the same bytes on any machine and locale.
void write_run_directory(const std::filesystem::path& dir, const RunData& run);

/// Reads whatever the directory holds: a missing file leaves its part empty, so a directory with only a
/// thesis-layout belt.csv or capsule.csv works. meta.json, when present, overrides options' sample period,
/// timer rate and IMU scale. Throws FormatError on a malformed file, IoError when a file cannot be read.
RunData read_run_directory(const std::filesystem::path& dir, const ReadOptions& options = {});

/// What meta.json says about a run (the scalar part only; no sample is read).
struct RunMeta {
  bool present = false;            ///< false: no meta.json, the other fields are the given defaults
  std::string version;             ///< wcefuse version that wrote the run
  std::string scenario;            ///< scenario name
  std::uint64_t seed = 0;          ///< simulation seed
  double sample_period_s = 0.02;   ///< s
  double capsule_timer_hz = 1000;  ///< Hz
  ImuScale imu_scale{};            ///< SI per LSB
};

/// Reads dir/meta.json (defaults from options when it is absent); throws FormatError when it is malformed.
RunMeta read_run_meta(const std::filesystem::path& dir, const ReadOptions& options = {});

/// Checks every checksum listed in dir/meta.json; returns one message per missing or mismatching file.
std::vector<std::string> verify_run_directory(const std::filesystem::path& dir);

/// The version string written into meta.json.
std::string io_version();

}  // namespace wf::golden::io
