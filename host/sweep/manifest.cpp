// Reading a sweep manifest strictly and enumerating its points (docs/sweep.md).
#include "host/sweep/manifest.hpp"

#include "golden/common/io/sha256.hpp"
#include "golden/testbed/toml_reader.hpp"
#include "host/chip_driver/precision.hpp"
#include "host/chip_driver/sim_run.hpp"
#include "host/sweep/formats_point.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>

namespace wf::host {

namespace {

namespace fs = std::filesystem;

// Hex digits of the content hash in a point id: 2^48 ids make a collision within one sweep negligible.
constexpr std::size_t kIdHashDigits = 12;
// Seeds are exact in a TOML number (a double) up to 2^53.
constexpr double kMaxSeed = 9007199254740992.0;
// The chip methods a point may run (host/chip_driver: ChipMethod names).
constexpr std::string_view kMethods[] = {"odometry-imu", "odometry-mag", "magnetofuse"};

/// A set name is part of file names and ids: letters, digits, '_' only.
bool valid_set_name(const std::string& n) {
  return !n.empty() && std::all_of(n.begin(), n.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

/// The overrides of a TOML file with one [formats] table (a set's file, or the manifest's `base`).
SetOverrides read_overrides_file(const fs::path& p) {
  const std::string text = read_text_file(p);
  const toml::table t = golden::parse_toml(text, p.string());
  golden::TomlReader root(&t, "", std::make_shared<const std::string>(p.string()));
  SetOverrides overrides = read_format_overrides(root.table("formats"));
  root.finish();
  return overrides;
}

/// `first`'s overrides, then `then`'s: a later override of the same field wins (formats_with_overrides
/// applies them in order).
SetOverrides concatenated(const SetOverrides& first, const SetOverrides& then) {
  SetOverrides all = first;
  all.formats.insert(all.formats.end(), then.formats.begin(), then.formats.end());
  all.knobs.insert(all.knobs.end(), then.knobs.begin(), then.knobs.end());
  return all;
}

/// A formats set: the manifest's base (the compiled chip's formats when it has none) with `overrides`.
FormatsSet formats_set(const std::string& name, const SetOverrides& base, const SetOverrides& overrides,
                       const std::string& where) {
  const SetOverrides all = concatenated(base, overrides);
  std::vector<model::FormatInfo> set = formats_with_overrides(all.formats, where);
  std::vector<model::KnobInfo> knobs = knobs_with_overrides(all.knobs, where);
  std::string sha = formats_set_sha256(set, knobs);
  return {name, std::move(set), std::move(sha), std::move(knobs)};
}

/// One [formats.NAME] entry: an inline table of overrides, or the path of a TOML with a [formats] table;
/// its overrides apply on top of the manifest's base.
FormatsSet read_set(golden::TomlReader& formats, const std::string& name, const SetOverrides& base,
                    const fs::path& manifest_dir, const std::string& file) {
  const std::uint32_t line = formats.line_of(name);
  bool is_path = false;
  try {
    (void)formats.table(name);
  } catch (const golden::ScenarioError&) {
    is_path = true;  // not a table: it must be a path (formats.string refuses anything else)
  }
  if (is_path) {
    const fs::path p = manifest_dir / formats.string(name, "");
    return formats_set(name, base, read_overrides_file(p), p.string());
  }
  return formats_set(name, base, read_format_overrides(formats.table(name)),
                     fmt::format("{}:{}: formats.{}", file, line, name));
}

std::size_t count(golden::TomlReader& t, std::string_view key, std::size_t def) {
  return static_cast<std::size_t>(t.integer(key, static_cast<std::int64_t>(def), 0, std::int64_t{1} << 40));
}

}  // namespace

std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw golden::ScenarioError(fmt::format("{}: cannot read", file.string()));
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string formats_set_sha256(const std::vector<model::FormatInfo>& set, const std::vector<model::KnobInfo>& knobs) {
  std::string canon;
  for (const model::FormatInfo& f : set) {
    canon += fmt::format("{} {} {} {} {} {}\n", f.name, f.w, f.i, f.is_signed ? 1 : 0, fx::name(f.quant), fx::name(f.ovf));
  }
  for (const model::KnobInfo& k : knobs) canon += fmt::format("knob {} {}\n", k.name, k.value);
  return golden::io::sha256_hex(canon);
}

bool is_compiled_set(const FormatsSet& set) {
  const std::vector<model::FormatInfo> chip(std::begin(model::kFormats), std::end(model::kFormats));
  const std::vector<model::KnobInfo> chip_knobs(std::begin(model::kKnobs), std::end(model::kKnobs));
  return formats_set_sha256(set.formats, set.knobs) == formats_set_sha256(chip, chip_knobs);
}

namespace {

/// read_manifest; `may_take_sets` is false for the manifest a `sets_from` names (one level: no cycles).
SweepManifest read_manifest_file(const std::string& file, const std::string& scenarios_dir, bool may_take_sets) {
  const std::string text = read_text_file(file);
  const toml::table doc = golden::parse_toml(text, file);
  const auto file_ptr = std::make_shared<const std::string>(file);
  golden::TomlReader root(&doc, "", file_ptr);
  const fs::path dir = fs::absolute(fs::path(file)).parent_path();
  SweepManifest m;
  m.file = file;
  golden::TomlReader sweep = root.table("sweep");
  if (!root.has("sweep")) sweep.fail("scenarios", "the manifest has no [sweep] table");

  // The base every set starts from: the compiled chip's formats, or a file of overrides to them (a study
  // that must stay what it measured after the chip's formats change names the formats it started from).
  // sets_from: the sets (and so the base) are another manifest's, by name, instead of copies of them.
  std::optional<SweepManifest> from;
  if (sweep.has("sets_from")) {
    const std::string name = sweep.string("sets_from", "");
    const fs::path p = dir / name;
    if (!may_take_sets) sweep.fail("sets_from", "a manifest that sets_from names takes no sets from another");
    if (sweep.has("base")) sweep.fail("base", "with sets_from the base is that manifest's: leave it out");
    if (!fs::is_regular_file(p)) sweep.fail("sets_from", fmt::format("'{}': no manifest {}", name, p.string()));
    from = read_manifest_file(p.string(), scenarios_dir, false);
    m.base_file = from->base_file;
    m.sets_file = fs::weakly_canonical(fs::absolute(p)).string();
  }
  SetOverrides base;
  if (sweep.has("base")) {
    const std::string name = sweep.string("base", "");
    const fs::path p = dir / name;
    if (!fs::is_regular_file(p)) sweep.fail("base", fmt::format("'{}': no formats file {}", name, p.string()));
    base = read_overrides_file(p);
    m.base_file = fs::weakly_canonical(fs::absolute(p)).string();
  }

  // Formats axis: names of "chip" (the base alone) or of [formats.NAME] sets.
  golden::TomlReader formats = root.table("formats");
  for (const std::string& name : sweep.strings("formats", {kChipFormats})) {
    if (std::any_of(m.formats_sets.begin(), m.formats_sets.end(), [&](const FormatsSet& s) { return s.name == name; }))
      sweep.fail("formats", fmt::format("'{}' is listed twice", name));
    if (from) {
      const auto set = std::find_if(from->formats_sets.begin(), from->formats_sets.end(),
                                    [&](const FormatsSet& s) { return s.name == name; });
      if (set == from->formats_sets.end())
        sweep.fail("formats", fmt::format("'{}' is not a formats set of {} (sets_from)", name, from->file));
      m.formats_sets.push_back(*set);
      continue;
    }
    if (name == kChipFormats) {
      m.formats_sets.push_back(formats_set(name, base, {}, m.base_file.empty() ? file : m.base_file));
      continue;
    }
    if (!valid_set_name(name)) sweep.fail("formats", fmt::format("'{}': a set name has letters, digits and '_' only", name));
    if (!formats.has(name)) sweep.fail("formats", fmt::format("'{}' is neither \"chip\" nor a [formats.{}] set", name, name));
    m.formats_sets.push_back(read_set(formats, name, base, dir, file));
  }
  for (const std::string& key : formats.keys()) {  // a set the axis does not list is probably a typo
    if (from) formats.fail(key, "with sets_from every set is that manifest's: define none here");
    if (std::none_of(m.formats_sets.begin(), m.formats_sets.end(), [&](const FormatsSet& s) { return s.name == key; }))
      formats.fail(key, "a formats set that [sweep] formats does not list");
  }

  // Scenario axis.
  const std::vector<std::string> scenarios = sweep.strings("scenarios", {});
  if (scenarios.empty()) sweep.fail("scenarios", "expected a non-empty array of scenario names or paths");
  for (const std::string& s : scenarios) {
    const bool is_path = s.find('/') != std::string::npos || fs::path(s).extension() == ".toml";
    const fs::path p = is_path ? dir / s : fs::path(scenarios_dir) / (s + ".toml");
    if (!fs::is_regular_file(p)) sweep.fail("scenarios", fmt::format("'{}': no scenario file {}", s, p.string()));
    const std::string abs = fs::weakly_canonical(fs::absolute(p)).string();
    if (std::find(m.scenario_files.begin(), m.scenario_files.end(), abs) != m.scenario_files.end())
      sweep.fail("scenarios", fmt::format("'{}' is listed twice", s));
    m.scenario_files.push_back(abs);
  }

  for (const double v : sweep.numbers("seeds", {}, 0.0, kMaxSeed)) {
    if (v != std::floor(v)) sweep.fail("seeds", fmt::format("{} is not an integer", v));
    m.seeds.push_back(static_cast<std::uint64_t>(v));
  }
  if (sweep.has("seeds") && m.seeds.empty()) sweep.fail("seeds", "an empty list (leave the key out for each scenario's own seed)");

  m.methods = sweep.strings("methods", {std::begin(kMethods), std::end(kMethods)});
  if (m.methods.empty()) sweep.fail("methods", "expected a non-empty array");
  for (const std::string& meth : m.methods) {
    if (std::find(std::begin(kMethods), std::end(kMethods), meth) == std::end(kMethods))
      sweep.fail("methods", fmt::format("'{}' is not one of odometry-imu, odometry-mag, magnetofuse", meth));
  }
  m.measures = sweep.strings("measure", {kMeasureAddedError});
  if (m.measures.empty()) sweep.fail("measure", "expected a non-empty array");
  for (const std::string& meas : m.measures) {
    if (meas != kMeasureAddedError && meas != kMeasureSignoff)
      sweep.fail("measure", fmt::format("'{}' is not a measure the sweep has (added_error, signoff; docs/sweep.md)", meas));
    if (std::count(m.measures.begin(), m.measures.end(), meas) > 1)
      sweep.fail("measure", fmt::format("'{}' is listed twice", meas));
  }
  if (!measures(m, kMeasureAddedError))  // the table's rows are the points; a sign-off is joined to them
    sweep.fail("measure", "must list \"added_error\" (the table's rows; the sign-off is joined to them)");
  // The sign-off's activity scenarios are golden scenarios by name: signoff.sh simulates
  // golden/scenarios/NAME.toml itself.
  m.signoff_activity = sweep.strings("signoff_activity", {});
  if (sweep.has("signoff_activity") && m.signoff_activity.empty())
    sweep.fail("signoff_activity", "an empty list (leave the key out for scripts/syn/signoff.toml's scenarios)");
  for (const std::string& s : m.signoff_activity) {
    if (!valid_set_name(s) || !fs::is_regular_file(fs::path(scenarios_dir) / (s + ".toml")))
      sweep.fail("signoff_activity", fmt::format("'{}': no scenario {}/{}.toml", s, scenarios_dir, s));
  }
  if (sweep.has("signoff_activity") && !measures(m, kMeasureSignoff))
    sweep.fail("signoff_activity", "set, but measure does not list \"signoff\"");
  m.max_samples = count(sweep, "max_samples", 0);
  m.max_solver_samples = count(sweep, "max_solver_samples", kMaxSolverSamples);
  sweep.finish();
  root.finish();
  return m;
}

}  // namespace

SweepManifest read_manifest(const std::string& file, const std::string& scenarios_dir) {
  return read_manifest_file(file, scenarios_dir, true);
}

SweepManifest with_sets(SweepManifest manifest, const std::vector<std::string>& names) {
  if (names.empty()) throw golden::ScenarioError(fmt::format("{}: --sets names no formats set", manifest.file));
  std::vector<FormatsSet> chosen;
  for (const std::string& name : names) {
    const auto has = [&](const FormatsSet& s) { return s.name == name; };
    if (std::any_of(chosen.begin(), chosen.end(), has))
      throw golden::ScenarioError(fmt::format("{}: --sets lists '{}' twice", manifest.file, name));
    const auto set = std::find_if(manifest.formats_sets.begin(), manifest.formats_sets.end(), has);
    if (set == manifest.formats_sets.end()) {
      std::string axis;
      for (const FormatsSet& s : manifest.formats_sets) axis += (axis.empty() ? "" : ", ") + s.name;
      throw golden::ScenarioError(
          fmt::format("{}: --sets: '{}' is not on the manifest's formats axis ({})", manifest.file, name, axis));
    }
    chosen.push_back(*set);
  }
  manifest.formats_sets = std::move(chosen);
  return manifest;
}

bool measures(const SweepManifest& manifest, std::string_view measure) {
  return std::find(manifest.measures.begin(), manifest.measures.end(), measure) != manifest.measures.end();
}

std::vector<SignoffPoint> signoff_points(const SweepManifest& m) {
  std::vector<SignoffPoint> out;
  if (!measures(m, kMeasureSignoff)) return out;
  std::string activity;
  for (const std::string& s : m.signoff_activity) activity += s + ",";
  for (const FormatsSet& set : m.formats_sets) {
    // What decides the sign-off's result in the manifest: the set and the activity scenarios (the flow's
    // other settings are scripts/syn/signoff.toml's and the RTL's, outside the manifest).
    const std::string hash =
        golden::io::sha256_hex(fmt::format("signoff\nformats {}\nactivity {}\n", set.sha256, activity)).substr(0, kIdHashDigits);
    out.push_back({fmt::format("signoff-{}-{}", set.name, hash), set.name, set.sha256, hash});
  }
  return out;
}

std::vector<SweepPoint> sweep_points(const SweepManifest& m) {
  std::vector<SweepPoint> out;
  std::string measures;
  for (const std::string& s : m.measures) measures += s + ",";
  for (const FormatsSet& set : m.formats_sets) {
    for (const std::string& file : m.scenario_files) {
      const std::string scenario = fs::path(file).stem().string();
      const std::string scenario_sha = golden::io::sha256_file(file);
      const std::vector<std::uint64_t> seeds = m.seeds.empty() ? std::vector<std::uint64_t>{scenario_seed(file)} : m.seeds;
      for (const std::uint64_t seed : seeds) {
        for (const std::string& method : m.methods) {
          // Everything that decides the point's result, and nothing else (no path, no time).
          const std::string content = fmt::format(
              "formats {}\nscenario {} {}\nseed {}\nmethod {}\nmax_samples {}\nmax_solver_samples {}\nmeasure {}\n",
              set.sha256, scenario, scenario_sha, seed, method, m.max_samples, m.max_solver_samples, measures);
          SweepPoint p;
          p.id = fmt::format("{}-{}-{}-s{}-{}", set.name, scenario, method, seed,
                             golden::io::sha256_hex(content).substr(0, kIdHashDigits));
          p.formats = set.name;
          p.formats_sha256 = set.sha256;
          p.scenario = scenario;
          p.scenario_file = file;
          p.seed = seed;
          p.method = method;
          out.push_back(p);
        }
      }
    }
  }
  return out;
}

}  // namespace wf::host
