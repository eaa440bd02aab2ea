// A sweep's sign-off job and its result file (docs/sweep.md, "Sign-off").
#include "host/sweep/signoff.hpp"

#include "golden/common/io/atomic_file.hpp"
#include "host/sweep/process.hpp"
#include "host/sweep/result_file.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <stdexcept>
#include <type_traits>

namespace wf::host {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

ordered_json signoff_axes(const SignoffPoint& s) {
  return ordered_json{{"id", s.id}, {"formats", s.formats}, {"formats_sha256", s.formats_sha256}, {"hash", s.hash}};
}

/// Calls f(key, field) for every measured field of a sign-off's result, in the JSON's order: the one list
/// the writer and the reader share. R is SignoffResult, const or not.
template <class R, class F>
void visit_signoff(R& r, F&& f) {
  f("ge", r.ge);
  f("flops", r.flops);
  f("fmax_mhz", r.fmax_mhz);
  f("clock_mhz", r.clock_mhz);
  f("energy_nj_per_sample", r.nj_per_sample);
  f("power_scenario", r.power_scenario);
  f("gate_level_mismatches", r.mismatches);
  f("gate_level_records", r.records);
  f("formats_pkg_sha256", r.formats_pkg_sha256);
}

template <class T>
void put(ordered_json& j, const char* key, const T& v) {
  j[key] = v;
}
template <class T>
void put(ordered_json& j, const char* key, const std::optional<T>& v) {
  j[key] = v ? ordered_json(*v) : ordered_json(nullptr);
}
template <class T>
void take(const ordered_json& j, const char* key, T& v) {
  v = j.at(key).get<T>();
}
template <class T>
void take(const ordered_json& j, const char* key, std::optional<T>& v) {
  const ordered_json& x = j.at(key);
  v = x.is_null() ? std::nullopt : std::optional<T>(x.get<T>());
}

}  // namespace

fs::path signoff_file(const fs::path& dir, const SignoffPoint& s) { return dir / "signoff" / (s.hash + ".json"); }

SignoffResult signoff_from_report(const SignoffPoint& s, const std::string& report, const std::string& where) {
  const ordered_json j = ordered_json::parse(report, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error(where + ": not a JSON object");
  SignoffResult r;
  r.point = s;
  try {
    r.ge = j.at("ge").get<double>();
    r.flops = j.at("flops").get<std::int64_t>();
    r.fmax_mhz = j.at("fmax_mhz").get<double>();
    r.formats_pkg_sha256 = j.value("formats_pkg_sha256", std::string());
    // A whole flow has these; the quick report (mapping and timing only) does not.
    if (j.contains("gate_level_mismatches")) {
      r.mismatches = j.at("gate_level_mismatches").get<std::int64_t>();
      r.records = j.at("gate_level_records").get<std::int64_t>();
      take(j, "clock_mhz", r.clock_mhz);
      take(j, "energy_nj_per_sample", r.nj_per_sample);
      take(j, "power_scenario", r.power_scenario);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", where, e.what()));
  }
  return r;
}

std::string signoff_json(const SignoffResult& r) {
  ordered_json j = signoff_axes(r.point);
  visit_signoff(r, [&j](const char* key, const auto& v) { put(j, key, v); });
  return j.dump(2) + "\n";
}

std::optional<SignoffResult> read_signoff(const fs::path& file, const SignoffPoint& s) {
  return read_result_file(file, signoff_axes(s), [&s](const ordered_json& j) {
    SignoffResult r;
    r.point = s;
    visit_signoff(r, [&j](const char* key, auto& v) { take(j, key, v); });
    return r;
  });
}

SignoffResult run_signoff(const SweepManifest& manifest, const SignoffPoint& s, const fs::path& dir,
                          const fs::path& source_dir, const fs::path& exe, const fs::path& pkg) {
  const fs::path work = dir / "signoff" / s.hash;
  fs::create_directories(work);
  std::vector<std::pair<std::string, std::string>> env = {{"WF_FORMATS_PKG", pkg.string()}, {"WCEFUSE", exe.string()}};
  if (!manifest.signoff_activity.empty()) {
    std::string list;
    for (const std::string& a : manifest.signoff_activity) list += (list.empty() ? "" : " ") + a;
    env.emplace_back("WF_SIGNOFF_SCENARIOS", list);
  }
  const fs::path log = work / "signoff.log";
  const fs::path script = source_dir / "scripts/syn/signoff.sh";
  const int rc = run_program({"bash", script.string(), work.string()}, env, log);
  fs::path report = work / "signoff.json";
  if (rc != 0) {
    // Stopped on gate-level mismatches: the netlist is not the model's for this set. That is a result
    // (the confirmation failed), reported with the mapping's area and timing and no energy.
    // No equivalence log: the flow stopped before the gate-level run, a failure rather than a result.
    const fs::path eq_log = work / "equivalence.log";
    const std::string eq = fs::exists(eq_log) ? read_text_file(eq_log) : std::string();
    std::smatch m;
    if (!std::regex_search(eq, m, std::regex("(^|\n)mismatches ([0-9]+)")) || m[2] == "0") {
      throw std::runtime_error(fmt::format("sign-off of formats set '{}' failed (exit code {}); log {}", s.formats, rc,
                                           log.string()));
    }
    const std::string mismatches = m[2];
    std::smatch rec;
    const bool has_records = std::regex_search(eq, rec, std::regex("(^|\n)records ([0-9]+)"));
    const fs::path quick = work / "quick";
    fs::create_directories(quick);
    for (const char* f : {"area.json", "sta_check.log"}) fs::copy_file(work / f, quick / f, fs::copy_options::overwrite_existing);
    const int qrc = run_program({"python3", (source_dir / "scripts/syn/signoff_report.py").string(), "--out", quick.string(),
                                 "--settings", (source_dir / "scripts/syn/signoff.toml").string(), "--top", "wf_top",
                                 "--quick", "--formats-pkg", pkg.string()},
                                {}, quick / "report.log");
    if (qrc != 0) throw std::runtime_error(fmt::format("sign-off of '{}': the area/timing report failed; {}", s.formats, (quick / "report.log").string()));
    SignoffResult r = signoff_from_report(s, read_text_file(quick / "signoff.json"), (quick / "signoff.json").string());
    r.mismatches = std::stoll(mismatches);
    r.records = has_records ? std::stoll(rec[2].str()) : 0;
    golden::io::write_file_atomic(signoff_file(dir, s), signoff_json(r));
    return r;
  }
  SignoffResult r = signoff_from_report(s, read_text_file(report), report.string());
  golden::io::write_file_atomic(signoff_file(dir, s), signoff_json(r));
  return r;
}

}  // namespace wf::host
