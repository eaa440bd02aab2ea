#pragma once
// truth.csv: ground truth with unit-named columns (docs/files.md):
//   t_s,arc_length_mm,path_length_mm,lumen_x_mm,lumen_y_mm,lumen_z_mm,body_x_mm,body_y_mm,body_z_mm,
//   belt_x_mm,belt_y_mm,belt_z_mm,qw,qx,qy,qz,hx,hy,hz,mx_Am2,my_Am2,mz_Am2,gut_moving,belt_moving
#include "golden/common/records/samples.hpp"
#include "golden/common/io/read_options.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wf::golden::io {

/// Writes truth.csv. Returns the SHA-256 hex of the bytes written.
std::string write_truth_csv(const std::filesystem::path& file, const std::vector<TruthSample>& truth);

/// Reads truth.csv; throws FormatError on any deviation from the layout.
std::vector<TruthSample> read_truth_csv(const std::filesystem::path& file, const ReadOptions& options = {});

}  // namespace wf::golden::io
