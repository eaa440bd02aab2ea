// The run directory: writes every part and meta.json; reads whatever parts are present.
#include "golden/common/io/run_dir.hpp"

#include "golden/common/io/belt_csv.hpp"
#include "golden/common/io/capsule_csv.hpp"
#include "golden/common/io/format_error.hpp"
#include "golden/common/io/sha256.hpp"
#include "golden/common/io/track_csv.hpp"
#include "golden/common/io/truth_csv.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

std::string write_text(const fs::path& file, const std::string& text) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "wb"), &std::fclose);
  if (!f) throw IoError(file.string() + ": cannot open for writing");
  if (std::fwrite(text.data(), 1, text.size(), f.get()) != text.size()) throw IoError(file.string() + ": write failed");
  if (std::fclose(f.release()) != 0) throw IoError(file.string() + ": write failed on close");
  return sha256_hex(text);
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
  json j;
  try {
    j = json::parse(read_text(file, kMaxMetaBytes));
  } catch (const json::exception& e) {
    throw FormatError(file, 0, {}, e.what());
  }
  if (!j.is_object()) throw FormatError(file, 0, {}, "not a JSON object");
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
  m.sample_period_s = positive(file, j, "sample_period_s");
  m.capsule_timer_hz = positive(file, j, "capsule_timer_hz");
  const auto s = j.find("imu_scale");
  if (s == j.end() || !s->is_object()) throw FormatError(file, 0, "imu_scale", "missing or not an object");
  m.imu_scale.accel_mps2_per_lsb = positive(file, *s, "accel_mps2_per_lsb");
  m.imu_scale.gyro_radps_per_lsb = positive(file, *s, "gyro_radps_per_lsb");
  m.imu_scale.mag_T_per_lsb = positive(file, *s, "mag_T_per_lsb");
  return m;
}

void write_run_directory(const fs::path& dir, const RunData& run) {
  fs::create_directories(dir);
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
  json meta;
  meta["format"] = kFormat;
  meta["version"] = io_version();
  meta["scenario"] = run.scenario_name;
  meta["seed"] = run.seed;
  meta["sample_period_s"] = run.sample_period_s;
  meta["capsule_timer_hz"] = run.capsule_timer_hz;
  meta["magnetometers"] = run.belt.empty() ? 0 : run.belt.front().b_T.size();
  meta["belt_cameras"] = run.belt.empty() ? 0 : run.belt.front().cameras.size();
  meta["capsule_cameras"] = run.capsule.empty() ? 0 : run.capsule.front().cameras.size();
  meta["imu_scale"] = {{"accel_mps2_per_lsb", run.imu_scale.accel_mps2_per_lsb},
                       {"gyro_radps_per_lsb", run.imu_scale.gyro_radps_per_lsb},
                       {"mag_T_per_lsb", run.imu_scale.mag_T_per_lsb}};
  meta["samples"] = {{"truth", run.truth.size()},
                     {"belt", run.belt.size()},
                     {"capsule", run.capsule.size()},
                     {"capsule_delivered", delivered}};
  meta["files"] = files;
  write_text(dir / kMeta, meta.dump(kJsonIndent) + "\n");
}

RunData read_run_directory(const fs::path& dir, const ReadOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(dir.string() + ": not a directory");
  if (options.verify_checksums && fs::exists(dir / kMeta)) {
    const auto problems = verify_run_directory(dir);
    if (!problems.empty()) throw FormatError(dir / kMeta, 0, "files", problems.front());
  }
  RunData run;
  ReadOptions opt = options;
  const RunMeta meta = read_run_meta(dir, options);
  run.seed = meta.seed;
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

std::vector<std::string> verify_run_directory(const fs::path& dir) {
  std::vector<std::string> problems;
  json j;
  try {
    j = json::parse(read_text(dir / kMeta, kMaxMetaBytes));
  } catch (const json::exception& e) {
    return {fmt::format("{}: {}", (dir / kMeta).string(), e.what())};
  }
  const auto files = j.find("files");
  if (files == j.end() || !files->is_object()) return {"meta.json: no \"files\" object"};
  for (const auto& [name, entry] : files->items()) {
    if (name.find('/') != std::string::npos || name == ".." || !entry.is_object() ||
        !entry.contains("sha256") || !entry["sha256"].is_string()) {
      problems.push_back(fmt::format("{}: bad entry in meta.json", name));
      continue;
    }
    const fs::path p = dir / name;
    if (!fs::exists(p)) {
      problems.push_back(fmt::format("{}: missing", name));
      continue;
    }
    if (sha256_file(p) != entry["sha256"].get<std::string>()) problems.push_back(fmt::format("{}: checksum differs", name));
  }
  return problems;
}

}  // namespace wf::golden::io
