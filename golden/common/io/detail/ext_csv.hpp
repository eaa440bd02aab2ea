#pragma once
// The rows of the _ext.csv sidecars (belt_ext.csv, capsule_ext.csv; docs/files.md): per sample its time
// t_s, the file's own extra columns, then each camera's surface quality. Shared by both files.
#include "golden/common/io/detail/csv_reader.hpp"
#include "golden/common/io/detail/csv_writer.hpp"
#include "golden/common/io/detail/layout.hpp"
#include "golden/common/records/samples.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace wf::golden::io::detail {

/// Writes one row per sample: t_s, the columns `extra(w, sample)` writes, the cameras' squal; returns close().
template <class Sample, class Extra>
std::string write_ext_rows(CsvWriter& w, const std::vector<Sample>& samples, Extra&& extra) {
  for (const Sample& s : samples) {
    w.fixed(s.t_s, kTimeDecimals, "t_s");
    extra(w, s);
    for (const CameraReport& c : s.cameras) w.integer(c.squal);
    w.end_row();
  }
  return w.close();
}

/// Reads the rows into `samples`, which the main file (named `main_file` in errors) has filled: one row per
/// sample, t_s increasing, `extra(r, sample)` reading columns 1 .. extra_columns, then `cams` squal columns.
template <class Sample, class Extra>
void read_ext_rows(CsvReader& r, std::vector<Sample>& samples, const char* main_file, std::size_t extra_columns,
                   std::size_t cams, Extra&& extra) {
  std::size_t i = 0;
  while (r.next()) {
    if (i >= samples.size()) {
      r.fail(CsvReader::npos, fmt::format("more rows than {} ({})", main_file, samples.size()));
    }
    samples[i].t_s = r.time(0, i == 0 ? kNoPreviousTime : samples[i - 1].t_s);
    extra(r, samples[i]);
    for (std::size_t c = 0; c < cams; ++c) {
      samples[i].cameras[c].squal = static_cast<std::uint8_t>(r.integer(1 + extra_columns + c, 0, kUint8Max));
    }
    ++i;
  }
  if (i != samples.size()) r.fail_file(fmt::format("{} rows, {} has {}", i, main_file, samples.size()));
}

}  // namespace wf::golden::io::detail
