// CsvWriter: buffered, hashed, locale-free CSV output.
#include "golden/common/io/detail/csv_writer.hpp"

#include "golden/common/io/format_error.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace wf::golden::io::detail {
namespace {

constexpr std::size_t kFlushBytes = std::size_t{1} << 20;  // write in 1 MiB blocks
constexpr int kMaxDecimals = 12;
constexpr double kMaxScaled = 9.0e18;  // below INT64_MAX, so llround cannot overflow

constexpr std::array<std::int64_t, kMaxDecimals + 1> kPow10 = {
    1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000,
    10000000000, 100000000000, 1000000000000};

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& file) : path_(file), file_(file) {}

void CsvWriter::sep() {
  if (!row_start_) buf_.push_back(',');
  row_start_ = false;
}

void CsvWriter::text(std::string_view s) {
  sep();
  buf_.append(s);
}

void CsvWriter::integer(std::int64_t v) {
  sep();
  const fmt::format_int f(v);
  buf_.append(f.data(), f.data() + f.size());
}

void CsvWriter::empty() { sep(); }

void CsvWriter::fixed(double v, int decimals, std::string_view column) {
  if (decimals < 0 || decimals > kMaxDecimals) throw std::invalid_argument("CsvWriter: bad decimals");
  const double scaled = v * static_cast<double>(kPow10[static_cast<std::size_t>(decimals)]);
  if (!std::isfinite(scaled) || std::fabs(scaled) >= kMaxScaled) {
    throw std::invalid_argument(fmt::format("{}: row {}: column '{}': value {} cannot be written",
                                            path_.string(), row_, column, v));
  }
  sep();
  const std::int64_t q = std::llround(scaled);
  const std::uint64_t a = q < 0 ? static_cast<std::uint64_t>(-q) : static_cast<std::uint64_t>(q);
  const auto p = static_cast<std::uint64_t>(kPow10[static_cast<std::size_t>(decimals)]);
  std::uint64_t ip = a / p;
  std::uint64_t fp = a % p;
  if (q < 0) buf_.push_back('-');
  const fmt::format_int fi(ip);
  buf_.append(fi.data(), fi.data() + fi.size());
  if (fp == 0) return;
  int nd = decimals;
  while (fp % 10 == 0) {
    fp /= 10;
    --nd;
  }
  buf_.push_back('.');
  std::array<char, kMaxDecimals> digits{};
  for (int i = nd - 1; i >= 0; --i) {
    digits[static_cast<std::size_t>(i)] = static_cast<char>('0' + fp % 10);
    fp /= 10;
  }
  buf_.append(digits.data(), digits.data() + nd);
}

void CsvWriter::end_row() {
  buf_.push_back('\n');
  row_start_ = true;
  ++row_;
  if (buf_.size() >= kFlushBytes) flush();
}

void CsvWriter::flush() {
  if (buf_.size() == 0) return;
  sha_.update(buf_.data(), buf_.size());
  file_.write(buf_.data(), buf_.size());
  buf_.clear();
}

std::string CsvWriter::close() {
  flush();
  file_.commit();
  return sha_.hex();
}

}  // namespace wf::golden::io::detail
