#pragma once
// Fast, deterministic CSV output: rows are formatted into a memory buffer (fmt, no locale) and flushed
// to the file in large blocks while the SHA-256 of the bytes is computed on the way. The file is an
// AtomicFile: it replaces the target only in close(), so a failed write leaves the previous file as it was.
#include "golden/common/io/atomic_file.hpp"
#include "golden/common/io/sha256.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace wf::golden::io::detail {

/// Writes one CSV file. Fields are separated by ',' and rows end with '\n'.
class CsvWriter {
 public:
  /// Starts writing the file (its temporary); throws IoError.
  explicit CsvWriter(const std::filesystem::path& file);
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Writes a header row from column names.
  template <typename Names>
  void header(const Names& names) {
    for (const auto& n : names) text(n);
    end_row();
  }
  /// A text field.
  void text(std::string_view s);
  /// An integer field.
  void integer(std::int64_t v);
  /// v rounded to `decimals` places (half away from zero), trailing zeros and a bare '.' dropped,
  /// "-0" written as "0". Throws std::invalid_argument naming `column` if v is not finite or too large.
  void fixed(double v, int decimals, std::string_view column);
  /// An empty field.
  void empty();
  /// Ends the row.
  void end_row();
  /// Flushes, commits (renames over the target) and returns the SHA-256 hex of everything written; throws IoError.
  std::string close();

 private:
  void sep();
  void flush();
  std::filesystem::path path_;
  AtomicFile file_;
  fmt::memory_buffer buf_;
  Sha256 sha_;
  bool row_start_ = true;
  std::uint64_t row_ = 1;
};

}  // namespace wf::golden::io::detail
