#pragma once
// What a reader needs to know that a thesis-layout file does not say, and the limits that keep a
// hostile or broken file from exhausting memory.
#include "golden/common/records/samples.hpp"

#include <cstddef>
#include <cstdint>

namespace wf::golden::io {

/// Reader settings. In a run directory, the values of meta.json (when present) replace the first three.
struct ReadOptions {
  double sample_period_s = 0.02;     ///< belt/truth sample period, s (belt.csv has no time column)
  double capsule_timer_hz = 1000.0;  ///< capsule timer tick rate, Hz (capsule.csv columns A, B)
  ImuScale imu_scale{};              ///< SI per LSB, to turn capsule.csv SI values back into raw codes
  /// Camera surface quality given to every report when no *_ext.csv file says otherwise. The thesis
  /// files carry no quality; 255 = "assume wall contact" so that thesis data is not discarded.
  std::uint8_t assumed_squal = 255;
  std::size_t max_line_bytes = std::size_t{1} << 16;          ///< longer lines are rejected, bytes
  std::uintmax_t max_file_bytes = std::uintmax_t{16} << 30;  ///< larger files are rejected, bytes (16 GiB)
  bool verify_checksums = true;  ///< read_run_directory: check each file against meta.json's size and SHA-256 first
};

}  // namespace wf::golden::io
