// CsvReader: block-buffered, size-bounded, strict field parsing with std::from_chars (locale-free).
#include "golden/common/io/detail/csv_reader.hpp"

#include "golden/common/io/detail/layout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <system_error>

namespace wf::golden::io::detail {
namespace {

constexpr std::size_t kBlockBytes = std::size_t{1} << 20;  // read in 1 MiB blocks
constexpr std::size_t kMinBlockBytes = 4096;
constexpr std::size_t kShownChars = 40;                     // longest field text quoted in a message

std::string shown(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, kShownChars)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? std::string(1, c) : fmt::format("\\x{:02x}", u);
  }
  if (s.size() > kShownChars) out += "...";
  return out;
}

}  // namespace

bool parse_plain_decimal(std::string_view s, double& out) {
  // Clinger's fast path: with at most 15 significant digits the mantissa m < 2^53 and 10^k (k <= 15) are
  // exact doubles, so m / 10^k is one correctly rounded operation - the same double as std::from_chars.
  constexpr std::size_t kMaxDigits = 15;
  static constexpr std::array<double, kMaxDigits + 1> kPow10 = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                                1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  std::size_t i = 0;
  const bool neg = !s.empty() && s[0] == '-';
  if (neg) ++i;
  std::uint64_t m = 0;
  std::size_t digits = 0;
  std::size_t frac = 0;
  bool dot = false;
  bool any = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c >= '0' && c <= '9') {
      any = true;
      if (m == 0 && c == '0') {
        if (dot) ++frac;  // leading zeros after the point scale, but are not significant
        continue;
      }
      if (++digits > kMaxDigits) return false;
      m = m * 10 + static_cast<std::uint64_t>(c - '0');
      if (dot) ++frac;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      return false;
    }
  }
  if (!any || frac > kMaxDigits || (dot && s.back() == '.')) return false;
  const double v = static_cast<double>(m) / kPow10[frac];
  out = neg ? -v : v;
  return true;
}

CsvReader::CsvReader(const std::filesystem::path& file, const ReadOptions& options)
    : path_(file), max_line_(options.max_line_bytes), max_file_(options.max_file_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw IoError(file.string() + ": not a readable file");
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > max_file_) {
    fail_file(fmt::format("file is {} bytes, more than the limit of {}", size, max_file_));
  }
  if (!ec) block_ = std::clamp<std::uintmax_t>(size + 1, kMinBlockBytes, kBlockBytes);  // small files, small buffer
  file_ = std::fopen(file.c_str(), "rb");
  if (file_ == nullptr) throw IoError(file.string() + ": cannot open for reading");
  std::string_view head;
  if (!read_line(head)) fail_file("empty file: no header row");
  split(head);
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    if (fields_[i].empty()) fail(npos, fmt::format("header field {} is empty", i + 1));
    header_.emplace_back(fields_[i]);
  }
}

CsvReader::~CsvReader() {
  if (file_ != nullptr) std::fclose(file_);
}

bool CsvReader::read_line(std::string_view& out) {
  for (;;) {
    const std::size_t nl = buf_.find('\n', pos_);
    if (nl != std::string::npos) {
      if (nl - pos_ > max_line_) {
        ++line_;
        fail(npos, fmt::format("line longer than the limit of {} bytes", max_line_));
      }
      out = std::string_view(buf_).substr(pos_, nl - pos_);
      if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
      pos_ = nl + 1;
      ++line_;
      return true;
    }
    if (buf_.size() - pos_ > max_line_) {
      ++line_;
      fail(npos, fmt::format("line longer than the limit of {} bytes", max_line_));
    }
    if (eof_) {
      if (pos_ < buf_.size()) {
        ++line_;
        fail(npos, "last line does not end with a newline (file truncated?)");
      }
      return false;
    }
    buf_.erase(0, pos_);
    pos_ = 0;
    const std::size_t old = buf_.size();
    buf_.resize(old + block_);
    const std::size_t n = std::fread(buf_.data() + old, 1, block_, file_);
    buf_.resize(old + n);
    if (std::ferror(file_)) throw IoError(path_.string() + ": read error");
    consumed_ += n;
    if (consumed_ > max_file_) fail_file(fmt::format("file is larger than the limit of {} bytes", max_file_));
    if (n < block_) eof_ = std::feof(file_) != 0 || n == 0;
  }
}

void CsvReader::split(std::string_view line) {
  fields_.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields_.push_back(line.substr(start));
      return;
    }
    fields_.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

bool CsvReader::next() {
  std::string_view line;
  if (!read_line(line)) return false;
  if (line.empty()) fail(npos, "empty line");
  split(line);
  if (fields_.size() < header_.size()) {
    fail(fields_.size(), fmt::format("missing: the row has {} fields, the header {}", fields_.size(),
                                     header_.size()));
  }
  if (fields_.size() > header_.size()) {
    fail(npos, fmt::format("the row has {} fields, the header {}", fields_.size(), header_.size()));
  }
  return true;
}

double CsvReader::real(std::size_t i) const {
  const std::string_view s = fields_[i];
  if (s.empty()) fail(i, "empty field, a number is required");
  double v = 0.0;
  if (parse_plain_decimal(s, v)) return v;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) fail(i, fmt::format("'{}' is out of range", shown(s)));
  if (ec != std::errc() || end != s.data() + s.size()) fail(i, fmt::format("'{}' is not a number", shown(s)));
  if (!std::isfinite(v)) fail(i, fmt::format("'{}' is not a finite number", shown(s)));
  return v;
}

double CsvReader::real_or_nan(std::size_t i) const {
  return fields_[i].empty() ? std::numeric_limits<double>::quiet_NaN() : real(i);
}

double CsvReader::real_within(std::size_t i, double limit) const {
  const double v = real(i);
  if (std::fabs(v) > limit) fail(i, fmt::format("{} is beyond the limit of {:g}", shown(fields_[i]), limit));
  return v;
}

double CsvReader::time(std::size_t i, double previous) const {
  const double t = real(i);
  if (std::fabs(t) > kMaxTimeS) fail(i, fmt::format("time {} s is beyond the limit of {:g} s", shown(fields_[i]), kMaxTimeS));
  if (!(t > previous)) fail(i, fmt::format("time {} s does not increase (previous row {} s)", shown(fields_[i]), previous));
  return t;
}

std::int64_t CsvReader::integer(std::size_t i, std::int64_t lo, std::int64_t hi) const {
  const std::string_view s = fields_[i];
  if (s.empty()) fail(i, "empty field, an integer is required");
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) fail(i, fmt::format("'{}' is out of range", shown(s)));
  if (ec != std::errc() || end != s.data() + s.size()) {
    fail(i, fmt::format("'{}' is not an integer", shown(s)));
  }
  if (v < lo || v > hi) fail(i, fmt::format("{} is outside [{}, {}]", v, lo, hi));
  return v;
}

void CsvReader::fail(std::size_t i, const std::string& reason) const {
  const std::string col = (i != npos && i < header_.size()) ? header_[i] : std::string();
  throw FormatError(path_, line_, col, reason);
}

void CsvReader::fail_file(const std::string& reason) const { throw FormatError(path_, 0, {}, reason); }

void expect_header(const CsvReader& r, const std::vector<std::string>& expected) {
  const auto& h = r.header();
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (i >= h.size()) {
      throw FormatError(r.path(), 1, expected[i], "header: column missing");
    }
    if (h[i] != expected[i]) {
      throw FormatError(r.path(), 1, expected[i],
                        fmt::format("header: expected '{}', found '{}'", expected[i], shown(h[i])));
    }
  }
  if (h.size() > expected.size()) {
    throw FormatError(r.path(), 1, {}, fmt::format("header: unexpected column '{}'", shown(h[expected.size()])));
  }
}

}  // namespace wf::golden::io::detail
