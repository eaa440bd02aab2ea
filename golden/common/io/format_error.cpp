// FormatError's message: "<file>:<line>: column '<column>': <reason>".
#include "golden/common/io/format_error.hpp"

namespace wf::golden::io {
namespace {

std::string compose(const std::filesystem::path& file, std::size_t line, const std::string& column,
                    const std::string& reason) {
  std::string m = file.string();
  if (line > 0) m += ":" + std::to_string(line);
  m += ": ";
  if (!column.empty()) m += "column '" + column + "': ";
  m += reason;
  return m;
}

}  // namespace

FormatError::FormatError(const std::filesystem::path& file, std::size_t line, const std::string& column,
                         const std::string& reason)
    : std::runtime_error(compose(file, line, column, reason)),
      file_(file),
      line_(line),
      column_(column),
      reason_(reason) {}

}  // namespace wf::golden::io
