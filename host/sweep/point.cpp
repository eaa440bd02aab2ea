// A sweep point's job, its result file, and the merged table (docs/sweep.md).
#include "host/sweep/point.hpp"
#include "host/sweep/result_file.hpp"

#include "golden/common/config/load.hpp"
#include "host/chip_driver/sim_run.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>

namespace wf::host {

namespace {

using nlohmann::ordered_json;

// Decimals of the table's errors (mm, deg): 1e-9 mm is far below any format's LSB the sweep can reach.
constexpr int kTableDecimals = 9;

ordered_json point_axes(const SweepPoint& p) {
  return ordered_json{{"id", p.id},         {"formats", p.formats}, {"formats_sha256", p.formats_sha256},
                      {"scenario", p.scenario}, {"seed", p.seed},   {"method", p.method}};
}

/// Calls f(key, field) for every measured field of a point's result, in the JSON's order: the one list
/// that the writer (result_row) and the reader (read_point) share. R is PointResult, const or not.
template <class R, class F>
void visit_measured(R& r, F&& f) {
  f("samples", r.samples);
  f("applies", r.applies);
  f("fixes", r.precision.fixes);
  f("rows", r.precision.rows);
  f("pos_mean_mm", r.precision.pos_mean_mm);
  f("pos_max_mm", r.precision.pos_max_mm);
  f("heading_mean_deg", r.precision.heading_mean_deg);
  f("heading_max_deg", r.precision.heading_max_deg);
  f("status", r.precision.status);
}

ordered_json result_row(const PointResult& r) {
  ordered_json j = point_axes(r.point);
  visit_measured(r, [&j](const char* key, const auto& v) { j[key] = v; });
  j["goals_met"] = r.applies && meets_goals(r.precision);
  return j;
}

/// The sign-off of a point's formats set among `signoffs`; null when the set has none.
const SignoffResult* signoff_of(const PointResult& r, const std::vector<SignoffResult>& signoffs) {
  for (const SignoffResult& s : signoffs) {
    if (s.point.formats == r.point.formats) return &s;
  }
  return nullptr;
}

ordered_json opt(const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); }

/// A table row: the point's result and its set's sign-off columns.
ordered_json table_row(const PointResult& r, const std::vector<SignoffResult>& signoffs) {
  ordered_json j = result_row(r);
  const SignoffResult* s = signoff_of(r, signoffs);
  j["signoff_ge"] = s != nullptr ? ordered_json(s->ge) : ordered_json(nullptr);
  j["signoff_fmax_mhz"] = s != nullptr ? ordered_json(s->fmax_mhz) : ordered_json(nullptr);
  j["signoff_nj_per_sample"] = s != nullptr ? opt(s->nj_per_sample) : ordered_json(nullptr);
  j["signoff_mismatches"] = s != nullptr ? ordered_json(s->mismatches) : ordered_json(nullptr);
  return j;
}

// Decimals of the sign-off columns: those of signoff.json (scripts/syn/signoff_report.py rounds so).
constexpr int kGeDecimals = 1;
constexpr int kFmaxDecimals = 3;
constexpr int kEnergyDecimals = 4;

void sort_rows(std::vector<PointResult>& results) {
  std::sort(results.begin(), results.end(), [](const PointResult& a, const PointResult& b) {
    return std::tie(a.point.formats, a.point.scenario, a.point.seed, a.point.method, a.point.id) <
           std::tie(b.point.formats, b.point.scenario, b.point.seed, b.point.method, b.point.id);
  });
}

std::string fixed(double v) { return fmt::format("{:.{}f}", v, kTableDecimals); }

}  // namespace

std::filesystem::path point_file(const std::filesystem::path& dir, const SweepPoint& p) {
  return dir / "points" / (p.id + ".json");
}

PointResult run_point(const SweepManifest& manifest, const SweepPoint& p) {
  const auto set = std::find_if(manifest.formats_sets.begin(), manifest.formats_sets.end(),
                                [&](const FormatsSet& s) { return s.name == p.formats; });
  if (set == manifest.formats_sets.end() || !is_compiled_set(*set)) {
    throw std::runtime_error(fmt::format("point {}: formats set '{}' is not the set this wcefuse was compiled with "
                                         "(a formats point runs from a build of its set; docs/sweep.md)",
                                         p.id, p.formats));
  }
  const SimulatedRun sim = simulate_file(p.scenario_file, manifest.max_samples, p.seed);
  const ScenarioPrecision sp = measure_precision(sim.run, golden::default_config(), sim.has_magnet,
                                                 manifest.max_solver_samples, {p.method});
  PointResult r;
  r.point = p;
  r.samples = sp.samples;
  r.applies = !sp.methods.empty();
  if (r.applies) r.precision = sp.methods.front();
  r.precision.method = p.method;
  return r;
}

std::string point_json(const PointResult& r) { return result_row(r).dump(2) + "\n"; }

std::optional<PointResult> read_point(const std::filesystem::path& file, const SweepPoint& p) {
  return read_result_file(file, point_axes(p), [&p](const ordered_json& j) {
    PointResult r;
    r.point = p;
    r.precision.method = p.method;
    visit_measured(r, [&j](const char* key, auto& v) { v = j.at(key).get<std::decay_t<decltype(v)>>(); });
    return r;
  });
}

std::string sweep_csv(std::vector<PointResult> results, const std::vector<SignoffResult>& signoffs) {
  sort_rows(results);
  std::ostringstream os;
  os << "formats,scenario,seed,method,id,samples,applies,fixes,rows,pos_mean_mm,pos_max_mm,heading_mean_deg,"
        "heading_max_deg,status,goals,signoff_ge,signoff_fmax_mhz,signoff_nj_per_sample,signoff_mismatches\n";
  for (const PointResult& r : results) {
    const MethodPrecision& m = r.precision;
    os << r.point.formats << ',' << r.point.scenario << ',' << r.point.seed << ',' << r.point.method << ','
       << r.point.id << ',' << r.samples << ',' << (r.applies ? 1 : 0) << ',' << (m.fixes.empty() ? "-" : m.fixes)
       << ',' << m.rows << ',' << fixed(m.pos_mean_mm) << ',' << fixed(m.pos_max_mm) << ','
       << fixed(m.heading_mean_deg) << ',' << fixed(m.heading_max_deg) << ',' << status_names(m.status) << ','
       << (!r.applies ? "n/a" : meets_goals(m) ? "met" : "missed");
    if (const SignoffResult* so = signoff_of(r, signoffs)) {
      os << ',' << fmt::format("{:.{}f}", so->ge, kGeDecimals) << ',' << fmt::format("{:.{}f}", so->fmax_mhz, kFmaxDecimals)
         << ',' << (so->nj_per_sample ? fmt::format("{:.{}f}", *so->nj_per_sample, kEnergyDecimals) : "-") << ','
         << so->mismatches << '\n';
    } else {
      os << ",-,-,-,-\n";  // no sign-off of this set (the manifest does not measure it)
    }
  }
  return os.str();
}

std::string sweep_json(std::vector<PointResult> results, const std::vector<SignoffResult>& signoffs) {
  sort_rows(results);
  ordered_json rows = ordered_json::array();
  for (const PointResult& r : results) rows.push_back(table_row(r, signoffs));
  std::vector<SignoffResult> sets = signoffs;
  std::sort(sets.begin(), sets.end(), [](const SignoffResult& a, const SignoffResult& b) { return a.point.formats < b.point.formats; });
  ordered_json so = ordered_json::array();
  for (const SignoffResult& s : sets) so.push_back(ordered_json::parse(signoff_json(s)));
  ordered_json j{{"goals", {{"pos_mean_mm", kGoalMeanMm}, {"pos_max_mm", kGoalMaxMm}, {"heading_max_deg", kGoalHeadingDeg}}},
                 {"points", rows},
                 {"signoff", so}};
  return j.dump(2) + "\n";
}

}  // namespace wf::host
