// belt.csv (thesis Fig 5.13) and belt_ext.csv.
#include "golden/common/io/belt_csv.hpp"

#include "golden/common/io/detail/csv_reader.hpp"
#include "golden/common/io/detail/csv_writer.hpp"
#include "golden/common/io/detail/ext_csv.hpp"
#include "golden/common/io/detail/layout.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace wf::golden::io {
namespace {

constexpr std::array<char, 3> kAxes = {'x', 'y', 'z'};

std::vector<std::string> belt_header(std::size_t mags, std::size_t cams) {
  std::vector<std::string> h;
  for (std::size_t m = 0; m < mags; ++m) {
    for (char a : kAxes) h.push_back(fmt::format("mag_{}_{}", m, a));
  }
  for (std::size_t c = 0; c < cams; ++c) {
    h.push_back(fmt::format("optic_{}_dx", c));
    h.push_back(fmt::format("optic_{}_dy", c));
  }
  return h;
}

std::vector<std::string> belt_ext_header(std::size_t cams) {
  std::vector<std::string> h{"t_s"};
  for (std::size_t c = 0; c < cams; ++c) h.push_back(fmt::format("optic_{}_squal", c));
  return h;
}

// The layout of a belt header: number of magnetometers (leading mag_i_x/y/z triplets) and cameras.
std::pair<std::size_t, std::size_t> belt_counts(const detail::CsvReader& r) {
  const auto& h = r.header();
  std::size_t mags = 0;
  while (3 * mags < h.size() && h[3 * mags].rfind("mag_", 0) == 0) ++mags;
  const std::size_t rest = h.size() - std::min(h.size(), 3 * mags);
  if (rest % 2 != 0) throw FormatError(r.path(), 1, {}, "header: odd number of optic_* columns");
  const std::size_t cams = rest / 2;
  if (mags + cams == 0) throw FormatError(r.path(), 1, {}, "header: no mag_* or optic_* columns");
  detail::expect_header(r, belt_header(mags, cams));
  return {mags, cams};
}

std::size_t belt_cameras(const std::vector<BeltSample>& belt) { return belt.front().cameras.size(); }

void check_belt_shape(const std::filesystem::path& file, const std::vector<BeltSample>& belt) {
  if (belt.empty()) throw std::invalid_argument(file.string() + ": no belt samples, layout unknown");
  for (std::size_t i = 0; i < belt.size(); ++i) {
    if (belt[i].b_T.size() != belt.front().b_T.size() || belt[i].cameras.size() != belt_cameras(belt)) {
      throw std::invalid_argument(
          fmt::format("{}: belt sample {} has a different sensor or camera count", file.string(), i));
    }
  }
}

}  // namespace

std::string write_belt_csv(const std::filesystem::path& file, const std::vector<BeltSample>& belt) {
  check_belt_shape(file, belt);
  const std::size_t mags = belt.front().b_T.size();
  const std::size_t cams = belt_cameras(belt);
  const auto names = belt_header(mags, cams);
  detail::CsvWriter w(file);
  w.header(names);
  for (const BeltSample& s : belt) {
    std::size_t col = 0;
    for (const Vec3& b : s.b_T) {
      for (int a = 0; a < 3; ++a) w.fixed(b[a] * units::kUtPerT, detail::kBeltFieldDecimals, names[col++]);
    }
    for (const CameraReport& c : s.cameras) {
      w.integer(c.dx);
      w.integer(c.dy);
    }
    w.end_row();
  }
  return w.close();
}

std::vector<BeltSample> read_belt_csv(const std::filesystem::path& file, const ReadOptions& options) {
  detail::CsvReader r(file, options);
  const auto [mags, cams] = belt_counts(r);
  std::vector<BeltSample> out;
  while (r.next()) {
    BeltSample s;
    s.t_s = static_cast<double>(out.size()) * options.sample_period_s;
    s.b_T.resize(mags);
    for (std::size_t m = 0; m < mags; ++m) {
      for (std::size_t a = 0; a < 3; ++a) s.b_T[m][static_cast<Eigen::Index>(a)] = r.real_within(3 * m + a, detail::kMaxBeltFieldUt) / units::kUtPerT;
    }
    s.cameras.resize(cams);
    for (std::size_t c = 0; c < cams; ++c) {
      const std::size_t col = 3 * mags + 2 * c;
      s.cameras[c].dx = static_cast<std::int8_t>(r.integer(col, detail::kInt8Min, detail::kInt8Max));
      s.cameras[c].dy = static_cast<std::int8_t>(r.integer(col + 1, detail::kInt8Min, detail::kInt8Max));
      s.cameras[c].squal = options.assumed_squal;
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::string write_belt_ext_csv(const std::filesystem::path& file, const std::vector<BeltSample>& belt) {
  check_belt_shape(file, belt);
  detail::CsvWriter w(file);
  w.header(belt_ext_header(belt_cameras(belt)));
  return detail::write_ext_rows(w, belt, [](detail::CsvWriter&, const BeltSample&) {});
}

void read_belt_ext_csv(const std::filesystem::path& file, std::vector<BeltSample>& belt,
                       const ReadOptions& options) {
  detail::CsvReader r(file, options);
  const std::size_t cams = belt.empty() ? r.header().size() - 1 : belt.front().cameras.size();
  detail::expect_header(r, belt_ext_header(cams));
  detail::read_ext_rows(r, belt, "belt.csv", 0, cams, [](detail::CsvReader&, BeltSample&) {});
}

}  // namespace wf::golden::io
