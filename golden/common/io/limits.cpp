// read_file_bounded and the memory check.
#include "golden/common/io/limits.hpp"

#include "golden/common/io/format_error.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>

namespace wf::golden::io {
namespace {

constexpr std::size_t kChunkBytes = std::size_t{1} << 16;
constexpr std::uintmax_t kKibibyte = 1024;
constexpr double kMebibyte = 1024.0 * 1024.0;
constexpr double kUsableMemoryFraction = 0.5;  // of MemAvailable: estimates are estimates, and others run too
constexpr double kPercent = 100.0;

}  // namespace

std::string read_file_bounded(const std::filesystem::path& file, std::uintmax_t limit, std::string_view what) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw IoError(fmt::format("{}: is a directory, not a {}", file.string(), what));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!f) throw IoError(fmt::format("{}: cannot open {}", file.string(), what));
  const auto size = std::filesystem::file_size(file, ec);  // fails for pipes and devices: checked on the way
  if (!ec && size > limit) {
    throw IoError(fmt::format("{}: {} bytes, more than the limit of {} bytes for a {}", file.string(), size, limit, what));
  }
  std::string text;
  std::string chunk(kChunkBytes, '\0');
  for (;;) {
    const std::size_t n = std::fread(chunk.data(), 1, chunk.size(), f.get());
    if (text.size() + n > limit) {
      throw IoError(fmt::format("{}: more than the limit of {} bytes for a {}", file.string(), limit, what));
    }
    text.append(chunk.data(), n);
    if (n < chunk.size()) break;
  }
  if (std::ferror(f.get())) throw IoError(fmt::format("{}: read error", file.string()));
  return text;
}

std::uintmax_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uintmax_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit) {
    if (key == "MemAvailable:") return kib * kKibibyte;
  }
  return std::numeric_limits<std::uintmax_t>::max();
}

void check_memory(std::uintmax_t bytes, const std::string& what) {
  const std::uintmax_t available = available_memory_bytes();
  const auto usable = static_cast<double>(available) * kUsableMemoryFraction;
  if (static_cast<double>(bytes) <= usable) return;
  throw ResourceError(fmt::format("{} needs {:.0f} MiB, more than {:.0f} % of the {:.0f} MiB of memory available "
                                  "(the rest is left for writing, the page cache and the system)",
                                  what, static_cast<double>(bytes) / kMebibyte, kUsableMemoryFraction * kPercent,
                                  static_cast<double>(available) / kMebibyte));
}

}  // namespace wf::golden::io
