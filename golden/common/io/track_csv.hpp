#pragma once
// track_<method>_<arith>.csv: an estimated track, t_s,x_mm,y_mm,z_mm,hx,hy,hz[,alpha] (docs/files.md).
#include "golden/common/records/samples.hpp"
#include "golden/common/io/read_options.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wf::golden::io {

/// The two parts of a track file's name.
struct TrackName {
  std::string method;  ///< e.g. "odometry-imu", "magnetic", "magnetofuse"
  std::string arith;   ///< "float", "fixed" or "rtl"
};

/// "track_<method>_<arith>.csv".
std::string track_file_name(std::string_view method, std::string_view arith);

/// Splits a file name (no directory) "track_<method>_<arith>.csv" at its last '_'; nullopt if it is not one.
std::optional<TrackName> parse_track_file_name(std::string_view file_name);

/// Writes a track; the alpha column is present only when some sample has a finite alpha. Returns SHA-256 hex.
std::string write_track_csv(const std::filesystem::path& file, const std::vector<TrackSample>& track);

/// Reads a track (with or without the alpha column; alpha = NaN when absent). Throws FormatError.
std::vector<TrackSample> read_track_csv(const std::filesystem::path& file, const ReadOptions& options = {});

}  // namespace wf::golden::io
