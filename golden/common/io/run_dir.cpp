// The run directory: writes every part and meta.json; reads whatever parts are present.
#include "golden/common/io/run_dir.hpp"

#include "golden/common/io/atomic_file.hpp"
#include "golden/common/io/belt_csv.hpp"
#include "golden/common/io/capsule_csv.hpp"
#include "golden/common/io/format_error.hpp"
#include "golden/common/io/limits.hpp"
#include "golden/common/io/sha256.hpp"
#include "golden/common/io/track_csv.hpp"
#include "golden/common/io/truth_csv.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc)
#include <fcntl.h>  // AT_FDCWD
#include <stdlib.h>  // mkdtemp

#include <sys/stat.h>  // umask, chmod

#include <algorithm>
#include <functional>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <future>
#include <memory>

namespace wf::golden::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kTruth = "truth.csv";
constexpr const char* kBelt = "belt.csv";
constexpr const char* kBeltExt = "belt_ext.csv";
constexpr const char* kCapsule = "capsule.csv";
constexpr const char* kCapsuleExt = "capsule_ext.csv";
constexpr const char* kScenario = "scenario.toml";
constexpr const char* kMeta = "meta.json";
constexpr const char* kFormat = "wcefuse-run-1";
constexpr std::uintmax_t kMaxMetaBytes = std::uintmax_t{1} << 20;  // meta.json is small; refuse more
constexpr int kJsonIndent = 2;

// The data files a run directory may hold, in the order they are read; meta.json lists the ones present.
constexpr std::array<const char*, 6> kDataFiles = {kScenario, kTruth, kBelt, kBeltExt, kCapsule, kCapsuleExt};
constexpr mode_t kDirMode = 0777;
// Memory the samples take per byte of their CSV text, at most: a record is up to about 1.5 times its text
// (vectors, doubles), and a growing vector holds up to twice what it uses.
constexpr std::uintmax_t kMemoryPerFileByte = 3;
constexpr int kMebibyteShift = 20;  // before the umask, as mkdir would create it

std::string write_text(const fs::path& file, const std::string& text) {
  write_file_atomic(file, text);
  return sha256_hex(text);
}

std::string os_error(const fs::path& p, const char* what) { return p.string() + ": " + what + ": " + std::strerror(errno); }

// A new, empty directory beside `dir` (same file system, so it can be renamed onto `dir`).
fs::path make_stage(const fs::path& dir) {
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  fs::create_directories(parent);
  remove_stale_temporaries(parent);  // staging directories of a killed simulate
  std::string pattern = temporary_pattern(dir);
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr) throw IoError(os_error(dir, "cannot create a staging directory beside it"));
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(buf.data(), kDirMode & ~mask);  // mkdtemp makes it private; a run directory is not
  return fs::path(buf.data());
}

// Removes a directory tree, ignoring errors (clean-up on a path that is already failing).
void remove_quietly(const fs::path& p) noexcept {
  std::error_code ec;
  fs::remove_all(p, ec);
}

// Puts the complete staged run at `dir`: a plain rename when `dir` is absent or empty, an atomic exchange
// (then removal of the old run) when replacing. A reader sees the old run or the new one, never a mix.
void install_stage(const fs::path& stage, const fs::path& dir, bool force) {
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  if (exists && !fs::is_directory(dir, ec)) throw IoError(dir.string() + ": exists and is not a directory");
  const bool empty = !exists || fs::is_empty(dir, ec);
  if (empty) {
    if (::rename(stage.c_str(), dir.c_str()) == 0) return;
    if (errno != ENOTEMPTY && errno != EEXIST) throw IoError(os_error(dir, "cannot move the new run into place"));
    // another writer filled it meanwhile: fall through to the non-empty case
  }
  if (!force) {
    throw IoError(dir.string() + ": directory is not empty; refusing to mix two runs (--force replaces it, "
                  "removing its old files, tracks and reports)");
  }
  if (::renameat2(AT_FDCWD, stage.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) != 0) {
    throw IoError(os_error(dir, "cannot exchange the old run with the new one"));
  }
  remove_quietly(stage);  // now holds the old run
}

std::string read_text(const fs::path& file, std::uintmax_t limit) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw IoError(file.string() + ": not a readable file");
  const auto size = fs::file_size(file, ec);
  if (ec) throw IoError(file.string() + ": cannot stat");
  if (size > limit) throw FormatError(file, 0, {}, fmt::format("file is {} bytes, more than the limit of {}", size, limit));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!f) throw IoError(file.string() + ": cannot open for reading");
  std::string text(static_cast<std::size_t>(size), '\0');
  const std::size_t n = std::fread(text.data(), 1, text.size(), f.get());
  text.resize(n);
  return text;
}

json file_entry(const fs::path& dir, const char* name, const std::string& sha) {
  return json{{"sha256", sha}, {"bytes", fs::file_size(dir / name)}};
}

// meta.json parsed, or a FormatError.
json read_meta_json(const fs::path& file) {
  try {
    json j = json::parse(read_text(file, kMaxMetaBytes));
    if (!j.is_object()) throw FormatError(file, 0, {}, "not a JSON object");
    return j;
  } catch (const json::exception& e) {
    throw FormatError(file, 0, {}, e.what());
  }
}

// What is wrong with one file against its meta.json entry (empty: nothing). `entry` is null when the
// file is not listed.
std::string check_file(const fs::path& dir, const std::string& name, const json* entry) {
  const fs::path p = dir / name;
  std::error_code ec;
  const bool present = fs::exists(p, ec);
  if (entry == nullptr) {
    return present ? "present but not listed in meta.json (left by another run or tool?)" : std::string();
  }
  if (!entry->is_object() || !entry->contains("sha256") || !(*entry)["sha256"].is_string() ||
      !entry->contains("bytes") || !(*entry)["bytes"].is_number_unsigned()) {
    return "meta.json's entry for it is malformed";
  }
  if (!present) return "listed in meta.json but missing";
  const auto size = fs::file_size(p, ec);
  const auto listed = (*entry)["bytes"].get<std::uintmax_t>();
  if (ec || size != listed) return fmt::format("is {} bytes, meta.json says {} (truncated or edited?)", size, listed);
  if (sha256_file(p) != (*entry)["sha256"].get<std::string>()) {
    return "content differs from the SHA-256 in meta.json (edited or damaged)";
  }
  return {};
}

// A positive finite number from meta.json, or a FormatError naming the key.
double positive(const fs::path& file, const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) throw FormatError(file, 0, key, "missing or not a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || !(v > 0.0)) throw FormatError(file, 0, key, "must be a positive number");
  return v;
}

}  // namespace

std::string io_version() { return WF_IO_VERSION; }

RunMeta read_run_meta(const fs::path& dir, const ReadOptions& options) {
  RunMeta m;
  m.sample_period_s = options.sample_period_s;
  m.capsule_timer_hz = options.capsule_timer_hz;
  m.imu_scale = options.imu_scale;
  const fs::path file = dir / kMeta;
  if (!fs::exists(file)) return m;
  const json j = read_meta_json(file);
  const auto format = j.find("format");
  if (format == j.end() || !format->is_string() || format->get<std::string>() != kFormat) {
    throw FormatError(file, 0, "format", fmt::format("expected \"{}\"", kFormat));
  }
  const auto text = [&](const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_string()) throw FormatError(file, 0, key, "missing or not a string");
    return it->get<std::string>();
  };
  m.present = true;
  m.version = text("version");
  m.scenario = text("scenario");
  const auto seed = j.find("seed");
  if (seed == j.end() || !seed->is_number_unsigned()) throw FormatError(file, 0, "seed", "missing or not an unsigned integer");
  m.seed = seed->get<std::uint64_t>();
  const auto device = j.find("device_seed");  // absent in runs written before device seeds
  if (device != j.end() && !device->is_number_unsigned())
    throw FormatError(file, 0, "device_seed", "not an unsigned integer");
  m.device_seed = device != j.end() ? device->get<std::uint64_t>() : m.seed;
  m.sample_period_s = positive(file, j, "sample_period_s");
  m.capsule_timer_hz = positive(file, j, "capsule_timer_hz");
  const auto s = j.find("imu_scale");
  if (s == j.end() || !s->is_object()) throw FormatError(file, 0, "imu_scale", "missing or not an object");
  m.imu_scale.accel_mps2_per_lsb = positive(file, *s, "accel_mps2_per_lsb");
  m.imu_scale.gyro_radps_per_lsb = positive(file, *s, "gyro_radps_per_lsb");
  m.imu_scale.mag_T_per_lsb = positive(file, *s, "mag_T_per_lsb");
  return m;
}

void write_run_directory(const fs::path& dir_given, const RunData& run, const RunWriteOptions& options) {
  fs::path target = dir_given.lexically_normal();
  if (target.filename().empty()) target = target.parent_path();  // "out/run/" names "out/run"
  std::error_code ec;
  if (!options.force && fs::exists(target, ec) && !(fs::is_directory(target, ec) && fs::is_empty(target, ec))) {
    throw IoError(target.string() + ": directory is not empty; refusing to mix two runs (--force replaces it, "
                  "removing its old files, tracks and reports)");
  }
  const fs::path dir = make_stage(target);
  try {
    write_run_files(dir, run);
    sync_directory(dir);
    install_stage(dir, target, options.force);
  } catch (...) {
    remove_quietly(dir);
    throw;
  }
  sync_directory(target.has_parent_path() ? target.parent_path() : fs::path("."));
}

void write_run_files(const fs::path& dir, const RunData& run) {
  // The three big files are independent: format and hash them on parallel threads (output is the same).
  using Digests = std::vector<std::pair<const char*, std::string>>;
  auto truth = std::async(std::launch::async, [&] { return Digests{{kTruth, write_truth_csv(dir / kTruth, run.truth)}}; });
  auto belt = std::async(std::launch::async, [&] {
    if (run.belt.empty()) return Digests{};
    return Digests{{kBelt, write_belt_csv(dir / kBelt, run.belt)}, {kBeltExt, write_belt_ext_csv(dir / kBeltExt, run.belt)}};
  });
  Digests capsule;
  if (!run.capsule.empty()) {
    capsule = {{kCapsule, write_capsule_csv(dir / kCapsule, run.capsule, run.imu_scale)},
               {kCapsuleExt, write_capsule_ext_csv(dir / kCapsuleExt, run.capsule)}};
  }
  json files = json::object();
  const auto add = [&](const char* name, const std::string& sha) { files[name] = file_entry(dir, name, sha); };
  for (auto* part : {&truth, &belt}) {
    for (const auto& [name, sha] : part->get()) add(name, sha);
  }
  for (const auto& [name, sha] : capsule) add(name, sha);
  add(kScenario, write_text(dir / kScenario, run.scenario_toml));

  const auto delivered = std::count_if(run.capsule.begin(), run.capsule.end(),
                                       [](const CapsuleSample& c) { return c.delivered; });
  const auto count_of = [](const auto& samples, auto field) {
    return samples.empty() ? std::size_t{0} : std::invoke(field, samples.front()).size();
  };
  const json meta = {
      {"format", kFormat},
      {"version", io_version()},
      {"scenario", run.scenario_name},
      {"seed", run.seed},
      {"device_seed", run.device_seed},
      {"sample_period_s", run.sample_period_s},
      {"capsule_timer_hz", run.capsule_timer_hz},
      {"magnetometers", count_of(run.belt, &BeltSample::b_T)},
      {"belt_cameras", count_of(run.belt, &BeltSample::cameras)},
      {"capsule_cameras", count_of(run.capsule, &CapsuleSample::cameras)},
      {"imu_scale",
       {{"accel_mps2_per_lsb", run.imu_scale.accel_mps2_per_lsb},
        {"gyro_radps_per_lsb", run.imu_scale.gyro_radps_per_lsb},
        {"mag_T_per_lsb", run.imu_scale.mag_T_per_lsb}}},
      {"samples",
       {{"truth", run.truth.size()},
        {"belt", run.belt.size()},
        {"capsule", run.capsule.size()},
        {"capsule_delivered", delivered}}},
      {"files", files},
  };
  write_text(dir / kMeta, meta.dump(kJsonIndent) + "\n");
}

RunData read_run_directory(const fs::path& dir, const ReadOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(dir.string() + ": not a directory");
  if (options.verify_checksums && fs::exists(dir / kMeta)) {
    std::vector<std::string> names(kDataFiles.begin(), kDataFiles.end());
    check_run_files(dir, names);
  }
  std::uintmax_t file_bytes = 0;
  for (const char* name : kDataFiles) {
    const auto size = fs::file_size(dir / name, ec);
    if (!ec) file_bytes += size;
  }
  check_memory(file_bytes * kMemoryPerFileByte,
               fmt::format("reading the run directory {} ({} MiB of files)", dir.string(), file_bytes >> kMebibyteShift));
  RunData run;
  ReadOptions opt = options;
  const RunMeta meta = read_run_meta(dir, options);
  run.seed = meta.seed;
  run.device_seed = meta.device_seed;
  run.scenario_name = meta.scenario;
  opt.sample_period_s = meta.sample_period_s;
  opt.capsule_timer_hz = meta.capsule_timer_hz;
  opt.imu_scale = meta.imu_scale;
  run.sample_period_s = opt.sample_period_s;
  run.capsule_timer_hz = opt.capsule_timer_hz;
  run.imu_scale = opt.imu_scale;
  if (fs::exists(dir / kScenario)) run.scenario_toml = read_text(dir / kScenario, opt.max_file_bytes);
  if (fs::exists(dir / kTruth)) run.truth = read_truth_csv(dir / kTruth, opt);
  if (fs::exists(dir / kBelt)) {
    run.belt = read_belt_csv(dir / kBelt, opt);
    if (fs::exists(dir / kBeltExt)) read_belt_ext_csv(dir / kBeltExt, run.belt, opt);
  }
  if (fs::exists(dir / kCapsule)) {
    run.capsule = read_capsule_csv(dir / kCapsule, opt);
    if (fs::exists(dir / kCapsuleExt)) read_capsule_ext_csv(dir / kCapsuleExt, run.capsule, opt);
  }
  return run;
}

std::vector<std::string> verify_run_files(const fs::path& dir, const std::vector<std::string>& names) {
  const json j = read_meta_json(dir / kMeta);
  const auto files = j.find("files");
  if (files == j.end() || !files->is_object()) return {(dir / kMeta).string() + ": no \"files\" object"};
  // Hash the files on parallel threads: the check then costs about the time of the largest file.
  std::vector<std::future<std::string>> checks;
  for (const std::string& name : names) {
    const auto it = files->find(name);
    const json* entry = it == files->end() ? nullptr : &*it;
    checks.push_back(std::async(std::launch::async, [&dir, name, entry] {
      const std::string why = check_file(dir, name, entry);
      return why.empty() ? why : (dir / name).string() + ": " + why;
    }));
  }
  std::vector<std::string> problems;
  for (auto& c : checks) {
    if (std::string p = c.get(); !p.empty()) problems.push_back(std::move(p));
  }
  return problems;
}

void check_run_files(const fs::path& dir, const std::vector<std::string>& names) {
  const auto problems = verify_run_files(dir, names);
  if (problems.empty()) return;
  std::string m = problems.front();
  if (problems.size() > 1) m += fmt::format(" (and {} more)", problems.size() - 1);
  throw IntegrityError(m + "; refusing to read the run (--no-verify reads it anyway)");
}

std::vector<std::string> verify_run_directory(const fs::path& dir) {
  const json j = read_meta_json(dir / kMeta);
  std::vector<std::string> names;
  if (const auto files = j.find("files"); files != j.end() && files->is_object()) {
    for (const auto& [name, entry] : files->items()) {
      if (name.find('/') != std::string::npos || name == ".." || name == ".") {
        return {fmt::format("{}: bad file name '{}' in meta.json", (dir / kMeta).string(), name)};
      }
      names.push_back(name);
    }
  }
  for (const char* name : kDataFiles) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.emplace_back(name);
  }
  return verify_run_files(dir, names);
}

std::string run_integrity_note(const fs::path& dir, bool verify) {
  std::error_code ec;
  if (!fs::exists(dir / kMeta, ec)) {
    return dir.string() + " has no meta.json (thesis layout?): its files are read without an integrity check";
  }
  if (!verify) return dir.string() + ": --no-verify: files not checked against meta.json";
  return {};
}

}  // namespace wf::golden::io
