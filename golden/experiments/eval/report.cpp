// The evaluation report as a text table and as JSON.
#include "golden/experiments/eval/evaluate.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace wf::golden::eval {
namespace {

using nlohmann::json;

constexpr int kJsonIndent = 2;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A table cell: the number with `decimals` places, or "-" when it is not finite.
std::string cell(double v, int decimals) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : "-"; }

json stats_json(const ErrorStats& s) {
  return {{"n", s.n}, {"mean_mm", num(s.mean_mm)}, {"std_mm", num(s.std_mm)}, {"rms_mm", num(s.rms_mm)},
          {"max_mm", num(s.max_mm)}};
}

json window_json(const Window& w) {
  return {{"start_s", w.start_s},
          {"end_s", w.end_s},
          {"samples", w.samples},
          {"mean_error_mm", num(w.mean_error_mm)},
          {"magnetic_mean_error_mm", num(w.magnetic_mean_error_mm)},
          {"rejection", num(w.rejection)}};
}

json disturbance_json(const Disturbance& d) {
  json windows = json::array();
  for (const Window& w : d.windows) windows.push_back(window_json(w));
  return {{"all", window_json(d.all)}, {"windows", windows}};
}

std::string short_name(const TrackReport& t) {
  if (t.method.empty()) return t.file;
  return t.method + "/" + t.arith;
}

}  // namespace

std::string format_table(const RunReport& rep) {
  std::string out = fmt::format("run {}  scenario {}  truth samples {}\n", rep.run_dir,
                                rep.scenario.empty() ? "-" : rep.scenario, rep.truth_samples);
  out += fmt::format("{:<24} {:<5} {:>8} | {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} | {:>7} {:>7} | {:>7} {:>7}\n",
                     "track", "frame", "matched", "mean", "std", "rms", "max", "body", "belt", "drift%",
                     "hdg_deg", "rej_gut", "rej_blt");
  out += fmt::format("{:<24} {:<5} {:>8} | {:^35} | {:^17} | {:>7} {:>7} | {:>7} {:>7}\n", "", "", "",
                     "lumen-frame position error, mm", "mean error, mm", "", "mean", "", "");
  for (const TrackReport& t : rep.tracks) {
    out += fmt::format("{:<24} {:<5} {:>8} | {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} | {:>7} {:>7} | {:>7} {:>7}\n",
                       short_name(t), frame_name(t.frame), t.matched, cell(t.lumen.mean_mm, 3), cell(t.lumen.std_mm, 3),
                       cell(t.lumen.rms_mm, 3), cell(t.lumen.max_mm, 3), cell(t.body.mean_mm, 3),
                       cell(t.belt.mean_mm, 3), cell(t.drift_percent, 2), cell(t.heading.mean_deg, 2),
                       cell(t.gut.all.rejection, 3), cell(t.belt_motion.all.rejection, 3));
  }
  return out;
}

std::string report_json(const RunReport& rep) {
  json tracks = json::array();
  for (const TrackReport& t : rep.tracks) {
    tracks.push_back({{"file", t.file},
                      {"method", t.method},
                      {"arith", t.arith},
                      {"frame", std::string(frame_name(t.frame))},
                      {"samples", t.samples},
                      {"matched", t.matched},
                      {"error_lumen", stats_json(t.lumen)},
                      {"error_body", stats_json(t.body)},
                      {"error_belt", stats_json(t.belt)},
                      {"distance_travelled_mm", num(t.distance_travelled_mm)},
                      {"final_error_mm", num(t.final_error_mm)},
                      {"drift_percent", num(t.drift_percent)},
                      {"net_distance_mm", num(t.net_distance_mm)},
                      {"distance_error_pct", num(t.distance_error_pct)},
                      {"estimated_path_mm", num(t.estimated_path_mm)},
                      {"path_scale_pct", num(t.path_scale_pct)},
                      {"max_excursion_mm", num(t.max_excursion_mm)},
                      {"heading_error",
                       {{"n", t.heading.n},
                        {"mean_deg", num(t.heading.mean_deg)},
                        {"rms_deg", num(t.heading.rms_deg)},
                        {"max_deg", num(t.heading.max_deg)}}},
                      {"gut_motion", disturbance_json(t.gut)},
                      {"belt_motion", disturbance_json(t.belt_motion)},
                      {"magnetic_reference", t.magnetic_reference}});
  }
  const json j = {{"run_dir", rep.run_dir},
                  {"scenario", rep.scenario},
                  {"truth_samples", rep.truth_samples},
                  {"tracks", tracks}};
  return j.dump(kJsonIndent) + "\n";
}

}  // namespace wf::golden::eval
