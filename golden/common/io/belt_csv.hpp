#pragma once
// belt.csv: the thesis's belt log (Fig 5.13) byte for byte, and its squal extension belt_ext.csv.
//   header  mag_0_x,mag_0_y,mag_0_z,...,mag_{M-1}_z,optic_0_dx,optic_0_dy,...,optic_{N-1}_dy
//   rows    field in uT, fixed 4 decimals with trailing zeros (and a bare '.') removed; counts as integers
// No time column: sample i is at t = i * sample_period_s. Layout details: docs/files.md.
#include "golden/common/records/samples.hpp"
#include "golden/common/io/read_options.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wf::golden::io {

/// Writes the thesis belt layout; all samples must have the same sensor and camera counts.
/// Returns the SHA-256 (lower-case hex) of the bytes written.
std::string write_belt_csv(const std::filesystem::path& file, const std::vector<BeltSample>& belt);

/// Reads the thesis belt layout; t_s = row index * options.sample_period_s, squal = options.assumed_squal.
/// Throws FormatError (file, line, column) on any deviation from the layout.
std::vector<BeltSample> read_belt_csv(const std::filesystem::path& file, const ReadOptions& options = {});

/// Writes belt_ext.csv (t_s,optic_0_squal,...): what belt.csv cannot hold. Returns its SHA-256 hex.
std::string write_belt_ext_csv(const std::filesystem::path& file, const std::vector<BeltSample>& belt);

/// Reads belt_ext.csv into samples already read from belt.csv (same row count and camera count).
void read_belt_ext_csv(const std::filesystem::path& file, std::vector<BeltSample>& belt,
                       const ReadOptions& options = {});

}  // namespace wf::golden::io
