// truth.csv: one row per simulated sample, every column named with its unit.
#include "golden/common/io/truth_csv.hpp"

#include "golden/common/io/detail/csv_reader.hpp"
#include "golden/common/io/detail/csv_writer.hpp"
#include "golden/common/io/detail/layout.hpp"

namespace wf::golden::io {
namespace {

const std::vector<std::string>& truth_header() {
  static const std::vector<std::string> h = {
      "t_s",       "arc_length_mm", "path_length_mm", "lumen_x_mm", "lumen_y_mm", "lumen_z_mm",
      "body_x_mm", "body_y_mm",     "body_z_mm",      "belt_x_mm",  "belt_y_mm",  "belt_z_mm",
      "qw",        "qx",            "qy",             "qz",         "hx",         "hy",
      "hz",        "mx_Am2",        "my_Am2",         "mz_Am2",     "gut_moving", "belt_moving"};
  return h;
}

}  // namespace

std::string write_truth_csv(const std::filesystem::path& file, const std::vector<TruthSample>& truth) {
  const auto& h = truth_header();
  detail::CsvWriter w(file);
  w.header(h);
  for (const TruthSample& s : truth) {
    std::size_t col = 0;
    const auto put = [&](double v, int decimals) { w.fixed(v, decimals, h[col++]); };
    put(s.t_s, detail::kTimeDecimals);
    put(s.arc_length_m * units::kMmPerM, detail::kLengthDecimals);
    put(s.path_length_m * units::kMmPerM, detail::kLengthDecimals);
    for (const Vec3* p : {&s.p_lumen_m, &s.p_body_m, &s.p_belt_m}) {
      for (int a = 0; a < 3; ++a) put((*p)[a] * units::kMmPerM, detail::kLengthDecimals);
    }
    for (double q : {s.q_body.w(), s.q_body.x(), s.q_body.y(), s.q_body.z()}) put(q, detail::kUnitDecimals);
    for (int a = 0; a < 3; ++a) put(s.heading_body[a], detail::kUnitDecimals);
    for (int a = 0; a < 3; ++a) put(s.moment_belt_Am2[a], detail::kMomentDecimals);
    w.integer(s.gut_moving ? 1 : 0);
    w.integer(s.belt_moving ? 1 : 0);
    w.end_row();
  }
  return w.close();
}

std::vector<TruthSample> read_truth_csv(const std::filesystem::path& file, const ReadOptions& options) {
  detail::CsvReader r(file, options);
  detail::expect_header(r, truth_header());
  std::vector<TruthSample> out;
  while (r.next()) {
    TruthSample s;
    std::size_t col = 0;
    const auto mm = [&] { return r.real_within(col++, detail::kMaxLengthMm) / units::kMmPerM; };
    const auto vec_mm = [&] {
      Vec3 v;
      for (int a = 0; a < 3; ++a) v[a] = mm();
      return v;
    };
    s.t_s = r.time(col++, out.empty() ? detail::kNoPreviousTime : out.back().t_s);
    s.arc_length_m = mm();
    s.path_length_m = mm();
    s.p_lumen_m = vec_mm();
    s.p_body_m = vec_mm();
    s.p_belt_m = vec_mm();
    const auto unit = [&] { return r.real_within(col++, detail::kMaxUnitComponent); };
    const double qw = unit();
    const double qx = unit();
    const double qy = unit();
    const double qz = unit();
    s.q_body = Quat(qw, qx, qy, qz);
    for (int a = 0; a < 3; ++a) s.heading_body[a] = unit();
    for (int a = 0; a < 3; ++a) s.moment_belt_Am2[a] = r.real_within(col++, detail::kMaxMomentAm2);
    s.gut_moving = r.integer(col++, 0, 1) == 1;
    s.belt_moving = r.integer(col++, 0, 1) == 1;
    out.push_back(s);
  }
  return out;
}

}  // namespace wf::golden::io
