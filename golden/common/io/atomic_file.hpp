#pragma once
// Atomic output: every file the tool writes appears at its path only when it is complete. The bytes go
// to a temporary file with a unique name in the same directory (so a second writer never shares it and
// the final rename stays on one file system); commit() flushes, fsyncs and renames it over the target.
// On any error, or when the writer is destroyed uncommitted, the temporary is removed and the previous
// file is left as it was. docs/files.md ("How files are written") describes what a user sees.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace wf::golden::io {

/// One output file being written; the target changes only in commit().
class AtomicFile {
 public:
  /// Creates the temporary next to `target` (the directory must exist); throws IoError.
  explicit AtomicFile(std::filesystem::path target);
  /// Removes the temporary unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends bytes to the temporary; throws IoError (disk full, file too large, ...).
  void write(const void* data, std::size_t size);
  /// Appends bytes to the temporary; throws IoError.
  void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
  /// Flushes and fsyncs the temporary, renames it over the target and fsyncs the directory; throws IoError.
  void commit();
  /// The final path.
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }

 private:
  void discard() noexcept;
  std::filesystem::path target_;
  std::filesystem::path temp_;
  int fd_ = -1;
  bool committed_ = false;
};

/// Writes `bytes` to `file` atomically (AtomicFile); throws IoError naming the file.
void write_file_atomic(const std::filesystem::path& file, std::string_view bytes);

/// Is `name` (a file name, no directory) one of the temporaries AtomicFile or the run-directory writer
/// create? Readers that list a directory skip them.
bool is_temporary_name(std::string_view name);

/// The temporary-name pattern for `target` in this process, for mkstemp/mkdtemp:
/// "<dir>/.<name>.tmp-<pid>-XXXXXX" (the pid lets a later writer recognise a dead writer's leftovers).
std::string temporary_pattern(const std::filesystem::path& target);

/// Removes the temporaries (files or staging directories) in `dir` left by writers that were killed: a
/// name of temporary_pattern()'s form whose process no longer runs on this machine and which was last
/// modified before this process started. A live writer's temporary is never touched. Errors are ignored
/// (clean-up is best effort); returns how many were removed. AtomicFile and the run-directory writer call
/// it for the directory they write into.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir) noexcept;

/// Fsyncs a directory so a rename inside it survives a crash; throws IoError.
void sync_directory(const std::filesystem::path& dir);

}  // namespace wf::golden::io
