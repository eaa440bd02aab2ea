#pragma once
// Limits before allocation: a file is read only up to a size limit (checked while reading, so a pipe or
// /dev/zero cannot exhaust memory either), and a run checks the memory it will need before reserving it.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace wf::golden::io {

/// Largest settings file (scenario, --config, --calibration) read, bytes: thousands of times a real one.
inline constexpr std::uintmax_t kMaxSettingsFileBytes = std::uintmax_t{4} << 20;
/// Largest chip trace read, bytes (an 8-hour exam's trace is about 0.3 GiB).
inline constexpr std::uintmax_t kMaxTraceFileBytes = std::uintmax_t{4} << 30;

/// The whole of `file` (a regular file, pipe or device), at most `limit` bytes. Throws IoError naming the
/// file, the limit and `what` the file was meant to be when it is larger or cannot be read.
std::string read_file_bounded(const std::filesystem::path& file, std::uintmax_t limit, std::string_view what);

/// Memory the system can still give this process, bytes (MemAvailable of /proc/meminfo; UINTMAX_MAX when
/// unknown, so an unknown system is never refused).
std::uintmax_t available_memory_bytes();

/// Throws ResourceError ("<what> needs N MiB, more than 50 % of the M MiB of memory available") unless
/// `bytes` fit in half the available memory. Called before a large reserve.
void check_memory(std::uintmax_t bytes, const std::string& what);

}  // namespace wf::golden::io
