#pragma once
// The one exception every run-directory reader throws for bad input: it names the file, the line and
// the column, so a user can open the file at the right place.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace wf::golden::io {

/// A file does not follow its documented layout (docs/files.md). line is 1-based; 0 = the whole file.
class FormatError : public std::runtime_error {
 public:
  /// Builds the message "<file>:<line>: column '<column>': <reason>" (parts left out when empty / 0).
  FormatError(const std::filesystem::path& file, std::size_t line, const std::string& column,
              const std::string& reason);

  /// The file that failed to parse.
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }
  /// 1-based line number of the offending row (the header is line 1); 0 when the file as a whole is bad.
  [[nodiscard]] std::size_t line() const noexcept { return line_; }
  /// Name of the offending column from the header; empty when the row as a whole is bad.
  [[nodiscard]] const std::string& column() const noexcept { return column_; }
  /// The reason alone, without file, line and column.
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }

 private:
  std::filesystem::path file_;
  std::size_t line_;
  std::string column_;
  std::string reason_;
};

/// A file could not be opened, read or written (operating-system failure, not a format problem).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run would need more memory (or another resource) than the machine has: refused before allocating.
class ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run directory's files do not match what its meta.json records (size, SHA-256, list of files).
class IntegrityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wf::golden::io
