// capsule.csv (thesis Fig 3.13) and capsule_ext.csv.
#include "golden/common/io/capsule_csv.hpp"

#include "golden/common/io/detail/csv_reader.hpp"
#include "golden/common/io/detail/csv_writer.hpp"
#include "golden/common/io/detail/ext_csv.hpp"
#include "golden/common/io/detail/layout.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace wf::golden::io {
namespace {

constexpr std::size_t kTimerColumns = 2;
constexpr std::size_t kImuColumns = 9;
constexpr std::uint32_t kByte = 256;
constexpr double kTimerWrap = 65536.0;  // the 16-bit timer's period, ticks

std::vector<std::string> capsule_header(std::size_t cams) {
  std::vector<std::string> h{"timer_hi", "timer_lo"};
  for (std::size_t c = 0; c < cams; ++c) {
    h.push_back(fmt::format("optic_{}_dy", c));
    h.push_back(fmt::format("optic_{}_dx", c));
  }
  for (const char* q : {"accel", "gyro", "mag"}) {
    for (const char* a : {"x", "y", "z"}) h.push_back(fmt::format("{}_{}", q, a));
  }
  return h;
}

std::vector<std::string> capsule_ext_header(std::size_t cams) {
  std::vector<std::string> h{"t_s", "delivered"};
  for (std::size_t c = 0; c < cams; ++c) h.push_back(fmt::format("optic_{}_squal", c));
  return h;
}

// The SI unit per LSB of the three IMU quantities, as written (accel m/s^2, gyro rad/s, mag uT).
std::array<double, 3> written_lsb(const ImuScale& s) {
  return {s.accel_mps2_per_lsb, s.gyro_radps_per_lsb, s.mag_T_per_lsb * units::kUtPerT};
}

void check_capsule_shape(const std::filesystem::path& file, const std::vector<CapsuleSample>& capsule) {
  if (capsule.empty()) throw std::invalid_argument(file.string() + ": no capsule samples, layout unknown");
  for (std::size_t i = 0; i < capsule.size(); ++i) {
    if (capsule[i].cameras.size() != capsule.front().cameras.size()) {
      throw std::invalid_argument(fmt::format("{}: capsule sample {} has a different camera count", file.string(), i));
    }
  }
}

void check_scale(const ImuScale& s) {
  for (double lsb : written_lsb(s)) {
    if (!(lsb > 0.0) || !std::isfinite(lsb)) throw std::invalid_argument("capsule.csv: IMU scale must be > 0");
  }
}

}  // namespace

int capsule_decimals(double lsb) {
  const int d = static_cast<int>(std::ceil(std::log10(10.0 / lsb)));
  return std::max(detail::kMinImuDecimals, d);
}

std::string write_capsule_csv(const std::filesystem::path& file, const std::vector<CapsuleSample>& capsule,
                              const ImuScale& scale) {
  check_capsule_shape(file, capsule);
  check_scale(scale);
  const std::size_t cams = capsule.front().cameras.size();
  const auto names = capsule_header(cams);
  const auto lsb = written_lsb(scale);
  const std::array<int, 3> dec = {capsule_decimals(lsb[0]), capsule_decimals(lsb[1]), capsule_decimals(lsb[2])};
  detail::CsvWriter w(file);
  w.header(names);
  for (const CapsuleSample& s : capsule) {
    w.integer(s.timer / kByte);
    w.integer(s.timer % kByte);
    for (const CameraReport& c : s.cameras) {
      w.integer(c.dy);
      w.integer(c.dx);
    }
    std::size_t col = kTimerColumns + 2 * cams;
    const std::array<const std::array<std::int16_t, 3>*, 3> raw = {&s.accel, &s.gyro, &s.mag};
    for (std::size_t q = 0; q < 3; ++q) {
      for (std::int16_t code : *raw[q]) w.fixed(code * lsb[q], dec[q], names[col++]);
    }
    w.end_row();
  }
  return w.close();
}

std::vector<CapsuleSample> read_capsule_csv(const std::filesystem::path& file, const ReadOptions& options) {
  check_scale(options.imu_scale);
  if (!(options.capsule_timer_hz > 0.0)) throw std::invalid_argument("capsule.csv: timer rate must be > 0");
  detail::CsvReader r(file, options);
  const std::size_t n = r.header().size();
  if (n < kTimerColumns + kImuColumns || (n - kTimerColumns - kImuColumns) % 2 != 0) {
    r.fail_file(fmt::format("header has {} columns; the layout has 11 + 2 per camera", n));
  }
  const std::size_t cams = (n - kTimerColumns - kImuColumns) / 2;
  detail::expect_header(r, capsule_header(cams));
  const auto lsb = written_lsb(options.imu_scale);
  std::vector<CapsuleSample> out;
  double wraps = 0.0;
  std::uint32_t prev = 0;
  while (r.next()) {
    CapsuleSample s;
    const auto hi = static_cast<std::uint32_t>(r.integer(0, 0, detail::kUint8Max));
    const auto lo = static_cast<std::uint32_t>(r.integer(1, 0, detail::kUint8Max));
    const std::uint32_t ticks = hi * kByte + lo;
    // The time column of this layout is the 16-bit timer: a lower value is a wrap, an equal one a time
    // that does not increase (a stuck timer or a duplicated row).
    if (!out.empty() && ticks == prev) r.fail(1, fmt::format("timer {} does not advance (same as the previous row)", ticks));
    if (!out.empty() && ticks < prev) wraps += kTimerWrap;
    prev = ticks;
    s.timer = static_cast<std::uint16_t>(ticks);
    s.t_s = (wraps + ticks) / options.capsule_timer_hz;
    s.cameras.resize(cams);
    for (std::size_t c = 0; c < cams; ++c) {
      s.cameras[c].dy = static_cast<std::int8_t>(r.integer(kTimerColumns + 2 * c, detail::kInt8Min, detail::kInt8Max));
      s.cameras[c].dx =
          static_cast<std::int8_t>(r.integer(kTimerColumns + 2 * c + 1, detail::kInt8Min, detail::kInt8Max));
      s.cameras[c].squal = options.assumed_squal;
    }
    std::size_t col = kTimerColumns + 2 * cams;
    const std::array<std::array<std::int16_t, 3>*, 3> raw = {&s.accel, &s.gyro, &s.mag};
    for (std::size_t q = 0; q < 3; ++q) {
      for (std::int16_t& code : *raw[q]) {
        const double v = std::round(r.real(col) / lsb[q]);
        if (v < static_cast<double>(detail::kInt16Min) || v > static_cast<double>(detail::kInt16Max)) {
          r.fail(col, fmt::format("'{}' is raw code {}, outside int16 at the configured scale",
                                  r.field(col), v));
        }
        code = static_cast<std::int16_t>(v);
        ++col;
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::string write_capsule_ext_csv(const std::filesystem::path& file, const std::vector<CapsuleSample>& capsule) {
  check_capsule_shape(file, capsule);
  detail::CsvWriter w(file);
  w.header(capsule_ext_header(capsule.front().cameras.size()));
  return detail::write_ext_rows(w, capsule,
                                [](detail::CsvWriter& cw, const CapsuleSample& s) { cw.integer(s.delivered ? 1 : 0); });
}

void read_capsule_ext_csv(const std::filesystem::path& file, std::vector<CapsuleSample>& capsule,
                          const ReadOptions& options) {
  detail::CsvReader r(file, options);
  const std::size_t cams = capsule.empty() ? r.header().size() - std::min<std::size_t>(2, r.header().size())
                                           : capsule.front().cameras.size();
  detail::expect_header(r, capsule_ext_header(cams));
  detail::read_ext_rows(r, capsule, "capsule.csv", 1, cams,
                        [](detail::CsvReader& cr, CapsuleSample& s) { s.delivered = cr.integer(1, 0, 1) == 1; });
}

}  // namespace wf::golden::io
