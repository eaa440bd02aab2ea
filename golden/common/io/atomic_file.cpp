// AtomicFile: unique temporary in the target's directory, fsync, rename.
#include "golden/common/io/atomic_file.hpp"

#include "golden/common/io/format_error.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <optional>
#include <vector>

namespace wf::golden::io {
namespace {

namespace fs = std::filesystem;

// Temporaries are hidden files "<.><name>.tmp-<pid>-XXXXXX": never matched by track_*.csv or *.toml globs.
constexpr std::string_view kTempMark = ".tmp-";
constexpr std::string_view kUniqueSuffix = "XXXXXX";  // what mkstemp/mkdtemp replace
constexpr mode_t kFileMode = 0666;  // before the umask, as fopen(..., "w") would create it

// When this process started, as the file clock sees it: a temporary modified after it may belong to a
// writer that started after us (on another machine sharing the directory), so it is never "stale".
const fs::file_time_type kProcessStart = fs::file_time_type::clock::now();

// The writer's pid in a temporary's name ".<name>.tmp-<pid>-XXXXXX", if the name has that form.
std::optional<pid_t> temporary_owner(std::string_view name) {
  if (name.empty() || name.front() != '.') return std::nullopt;
  const auto mark = name.rfind(kTempMark);
  if (mark == std::string_view::npos) return std::nullopt;
  const std::string_view rest = name.substr(mark + kTempMark.size());
  const auto dash = rest.find('-');
  if (dash == std::string_view::npos || rest.size() - dash - 1 != kUniqueSuffix.size()) return std::nullopt;
  pid_t pid = 0;
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + dash, pid);
  if (ec != std::errc() || end != rest.data() + dash || pid <= 0) return std::nullopt;
  return pid;
}

// Does a process with this pid run on this machine? (EPERM: it runs, under another user.)
bool process_alive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

std::string os_error(const fs::path& file, const char* what) {
  return file.string() + ": " + what + ": " + std::strerror(errno);
}

}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  remove_stale_temporaries(target_.has_parent_path() ? target_.parent_path() : fs::path("."));
  std::string pattern = temporary_pattern(target_);
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  fd_ = ::mkostemp(buf.data(), O_CLOEXEC);
  if (fd_ < 0) throw IoError(os_error(target_, "cannot create a temporary file to write it"));
  temp_ = fs::path(buf.data());
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd_, kFileMode & ~mask) != 0) {
    const std::string m = os_error(temp_, "cannot set permissions");
    discard();
    throw IoError(m);
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
}

void AtomicFile::write(const void* data, std::size_t size) {
  if (fd_ < 0) throw IoError(target_.string() + ": write after commit or failure");
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string m = os_error(target_, "write failed (previous file left as it was)");
      discard();
      throw IoError(m);
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

void AtomicFile::commit() {
  if (fd_ < 0) throw IoError(target_.string() + ": commit after commit or failure");
  if (::fsync(fd_) != 0 || ::close(fd_) != 0) {
    fd_ = -1;
    const std::string m = os_error(target_, "flush failed (previous file left as it was)");
    discard();
    throw IoError(m);
  }
  fd_ = -1;
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const std::string m = os_error(target_, "cannot replace");
    discard();
    throw IoError(m);
  }
  committed_ = true;
  temp_.clear();
  sync_directory(target_.has_parent_path() ? target_.parent_path() : fs::path("."));
}

void write_file_atomic(const fs::path& file, std::string_view bytes) {
  AtomicFile f(file);
  f.write(bytes);
  f.commit();
}

bool is_temporary_name(std::string_view name) {
  return !name.empty() && name.front() == '.' && name.find(kTempMark) != std::string_view::npos;
}

std::string temporary_pattern(const fs::path& target) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  return (dir / ("." + target.filename().string() + std::string(kTempMark) + std::to_string(::getpid()) + "-" +
                 std::string(kUniqueSuffix)))
      .string();
}

std::size_t remove_stale_temporaries(const fs::path& dir) noexcept {
  std::size_t removed = 0;
  try {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      const auto owner = temporary_owner(name);
      if (!owner || *owner == ::getpid() || process_alive(*owner)) continue;
      const auto modified = fs::last_write_time(e.path(), ec);
      if (ec || modified >= kProcessStart) continue;
      if (fs::remove_all(e.path(), ec) > 0 && !ec) ++removed;
    }
  } catch (...) {
    // best effort: a directory that cannot be listed or cleaned is left as it is
  }
  return removed;
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw IoError(os_error(dir, "cannot open directory to sync it"));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw IoError(os_error(dir, "cannot sync directory"));
}

}  // namespace wf::golden::io
