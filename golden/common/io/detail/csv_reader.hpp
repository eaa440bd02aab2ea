#pragma once
// Strict, bounded CSV input: the file is read in blocks (never whole), every line must end with '\n'
// (an optional '\r' before it is dropped), lines and the file are size-limited, and every field is
// parsed in full or rejected with a FormatError naming the file, line and column.
#include "golden/common/io/format_error.hpp"
#include "golden/common/io/read_options.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace wf::golden::io::detail {

/// The `previous` time to give CsvReader::time for the first row.
inline constexpr double kNoPreviousTime = -std::numeric_limits<double>::infinity();

/// Reads one CSV file row by row; the first row is the header.
class CsvReader {
 public:
  /// Opens the file and reads the header; throws IoError / FormatError.
  CsvReader(const std::filesystem::path& file, const ReadOptions& options);
  ~CsvReader();
  CsvReader(const CsvReader&) = delete;
  CsvReader& operator=(const CsvReader&) = delete;

  /// Column names of the header row.
  [[nodiscard]] const std::vector<std::string>& header() const { return header_; }
  /// Advances to the next data row (its field count must match the header); false at end of file.
  bool next();
  /// 1-based line number of the current row.
  [[nodiscard]] std::size_t line() const { return line_; }
  /// Raw text of field i of the current row.
  [[nodiscard]] std::string_view field(std::size_t i) const { return fields_[i]; }
  /// Field i as a finite double.
  [[nodiscard]] double real(std::size_t i) const;
  /// Field i as a double with |v| <= limit (a physical bound from layout.hpp).
  [[nodiscard]] double real_within(std::size_t i, double limit) const;
  /// Field i as a finite double, or NaN if the field is empty.
  [[nodiscard]] double real_or_nan(std::size_t i) const;
  /// Field i as a time, s: finite, |t| <= kMaxTimeS (layout.hpp) and later than `previous` (the time of
  /// the row before; -infinity for the first row): time columns are finite and strictly increasing.
  [[nodiscard]] double time(std::size_t i, double previous) const;
  /// Field i as an integer in [lo, hi].
  [[nodiscard]] std::int64_t integer(std::size_t i, std::int64_t lo, std::int64_t hi) const;
  /// Throws a FormatError for column i (or the whole row when i == npos) of the current line.
  [[noreturn]] void fail(std::size_t i, const std::string& reason) const;
  /// Throws a FormatError for the whole file (line 0).
  [[noreturn]] void fail_file(const std::string& reason) const;
  /// The file's path.
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

 private:
  bool read_line(std::string_view& out);
  void split(std::string_view line);
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::size_t max_line_;
  std::uintmax_t max_file_;
  std::uintmax_t consumed_ = 0;
  std::size_t block_ = std::size_t{1} << 20;  ///< bytes per read, smaller for small files
  std::string buf_;
  std::size_t pos_ = 0;
  bool eof_ = false;
  std::size_t line_ = 0;
  std::vector<std::string> header_;
  std::vector<std::string_view> fields_;
};

/// Parses [-]digits[.digits] with at most 15 significant digits exactly as std::from_chars would (the
/// common case, several times faster); false for anything else, which the caller hands to from_chars.
bool parse_plain_decimal(std::string_view s, double& out);

/// Throws FormatError unless the header equals `expected` exactly (names the first differing column).
void expect_header(const CsvReader& r, const std::vector<std::string>& expected);

}  // namespace wf::golden::io::detail
