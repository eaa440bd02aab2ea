// track_<method>_<arith>.csv: an estimated track in the frame of its method.
#include "golden/common/io/track_csv.hpp"

#include "golden/common/io/detail/csv_reader.hpp"
#include "golden/common/io/detail/csv_writer.hpp"
#include "golden/common/io/detail/layout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace wf::golden::io {
namespace {

const std::vector<std::string>& track_header(bool alpha) {
  static const std::vector<std::string> base = {"t_s", "x_mm", "y_mm", "z_mm", "hx", "hy", "hz"};
  static const std::vector<std::string> with_alpha = [] {
    auto h = base;
    h.emplace_back("alpha");
    return h;
  }();
  return alpha ? with_alpha : base;
}

constexpr std::string_view kPrefix = "track_";
constexpr std::string_view kSuffix = ".csv";

}  // namespace

std::string track_file_name(std::string_view method, std::string_view arith) {
  return fmt::format("{}{}_{}{}", kPrefix, method, arith, kSuffix);
}

std::optional<TrackName> parse_track_file_name(std::string_view name) {
  if (name.size() <= kPrefix.size() + kSuffix.size() || name.substr(0, kPrefix.size()) != kPrefix ||
      name.substr(name.size() - kSuffix.size()) != kSuffix) {
    return std::nullopt;
  }
  const std::string_view stem = name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
  const std::size_t us = stem.rfind('_');
  if (us == std::string_view::npos || us == 0 || us + 1 == stem.size()) return std::nullopt;
  return TrackName{std::string(stem.substr(0, us)), std::string(stem.substr(us + 1))};
}

std::string write_track_csv(const std::filesystem::path& file, const std::vector<TrackSample>& track) {
  const bool alpha = std::any_of(track.begin(), track.end(), [](const TrackSample& s) { return std::isfinite(s.alpha); });
  const auto& h = track_header(alpha);
  detail::CsvWriter w(file);
  w.header(h);
  for (const TrackSample& s : track) {
    w.fixed(s.t_s, detail::kTimeDecimals, h[0]);
    for (int a = 0; a < 3; ++a) w.fixed(s.p_m[a] * units::kMmPerM, detail::kLengthDecimals, h[1 + static_cast<std::size_t>(a)]);
    for (int a = 0; a < 3; ++a) w.fixed(s.heading[a], detail::kUnitDecimals, h[4 + static_cast<std::size_t>(a)]);
    if (alpha) {
      if (std::isfinite(s.alpha)) {
        w.fixed(s.alpha, detail::kUnitDecimals, h[7]);
      } else {
        w.empty();
      }
    }
    w.end_row();
  }
  return w.close();
}

std::vector<TrackSample> read_track_csv(const std::filesystem::path& file, const ReadOptions& options) {
  detail::CsvReader r(file, options);
  const bool alpha = r.header().size() == track_header(true).size();
  detail::expect_header(r, track_header(alpha));
  std::vector<TrackSample> out;
  while (r.next()) {
    TrackSample s;
    s.t_s = r.time(0, out.empty() ? detail::kNoPreviousTime : out.back().t_s);
    for (int a = 0; a < 3; ++a) {
      s.p_m[a] = r.real_within(1 + static_cast<std::size_t>(a), detail::kMaxLengthMm) / units::kMmPerM;
    }
    for (int a = 0; a < 3; ++a) s.heading[a] = r.real_within(4 + static_cast<std::size_t>(a), detail::kMaxUnitComponent);
    if (alpha && !r.field(7).empty()) s.alpha = r.real_within(7, detail::kMaxUnitComponent);
    out.push_back(s);
  }
  return out;
}

}  // namespace wf::golden::io
