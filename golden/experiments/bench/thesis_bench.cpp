#include "golden/experiments/bench/thesis_bench.hpp"

#include "golden/algorithms/fusion/register.hpp"
#include "golden/algorithms/localize/registry.hpp"
#include "golden/common/io/atomic_file.hpp"
#include "golden/common/records/units.hpp"
#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace wf::golden::fusion {

namespace {

constexpr double kMm = units::kMmPerM;
constexpr double kPercent = units::kPercent;
constexpr double kSameTime_s = 1e-9;  // CSV rows: a track sample this close to a truth time is "at" it
constexpr const char* kFloat = "float";
const char* const kMagnetic = "magnetic";
const char* const kFused = "magnetofuse";

// All methods' tracks on one run, by column name.
using MethodTracks = std::map<std::string, std::vector<TrackSample>>;

// The localizer of `method` in `arith`; a method with no chip implementation at all (magnetic: the host
// solver) runs in float whatever the bench's arithmetic.
const LocalizerEntry& localizer(const std::string& method, const std::string& arith) {
  const LocalizerEntry* e = find_localizer(method, arith);
  if (e == nullptr) {
    bool chip_method = false;
    for (const LocalizerEntry& r : registered_localizers())
      chip_method = chip_method || (r.method == method && r.fn && r.arith != kFloat);
    if (!chip_method) e = find_localizer(method, kFloat);
  }
  if (e == nullptr || !e->fn)
    throw std::runtime_error("bench thesis: no localizer registered for " + method + "/" + arith);
  return *e;
}

// The bench's localizers by column, each looked up in the registry once per bench.
using Localizers = std::vector<std::pair<std::string, LocalizerEntry>>;

std::vector<TrackSample> localize(const LocalizerEntry& e, const RunData& run, const Config& config) {
  LocalizeOptions lo;
  lo.method = e.method;
  lo.arith = e.arith;
  lo.quiet = true;  // the bench tabulates errors; sensor warnings would bury the progress bar
  return e.fn(run, config, lo);
}

MethodTracks run_methods(const RunData& run, const Localizers& localizers, const Config& config) {
  MethodTracks m;
  for (const auto& [name, e] : localizers) m[name] = localize(e, run, config);
  return m;
}

// Wide CSV for the plots: t, truth (lumen), each method (latest row at or before t), mm.
void write_tracks_csv(const std::string& path, const RunData& run, const MethodTracks& m) {
  std::ostringstream f;
  f << "t_s,truth_x_mm,truth_y_mm,truth_z_mm";
  for (const auto& [name, tr] : m) f << ',' << name << "_x_mm," << name << "_y_mm," << name << "_z_mm";
  f << '\n';
  std::map<std::string, std::size_t> cursor;
  for (std::size_t k = 0; k < run.truth.size(); ++k) {
    const auto& t = run.truth[k];
    f << t.t_s << ',' << t.p_lumen_m.x() * kMm << ',' << t.p_lumen_m.y() * kMm << ',' << t.p_lumen_m.z() * kMm;
    for (const auto& [name, tr] : m) {
      std::size_t& c = cursor[name];
      while (c + 1 < tr.size() && tr[c + 1].t_s <= t.t_s + kSameTime_s) ++c;
      if (tr.empty() || tr[c].t_s > t.t_s + kSameTime_s) {
        f << ",,,";
      } else {
        f << ',' << tr[c].p_m.x() * kMm << ',' << tr[c].p_m.y() * kMm << ',' << tr[c].p_m.z() * kMm;
      }
    }
    f << '\n';
  }
  io::write_file_atomic(path, f.str());
}

Scenario load_file(const BenchOptions& o, const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(o.scenarios_dir) / (name + ".toml");
  if (!std::filesystem::exists(p)) throw std::runtime_error("bench thesis: scenario file missing: " + p.string());
  return load_scenario(p);
}

RunData simulate_file(const BenchOptions& o, const std::string& name) {
  Scenario sc = load_file(o, name);
  if (o.calibration.apply) {
    sc.belt.position_error_m = o.calibration.belt_position_error_m;
    sc.belt.noise_rms_T = o.calibration.belt_noise_rms_T;
    sc.belt.gain_error = o.calibration.belt_gain_error;
    sc.belt.misalignment_rad = o.calibration.belt_misalignment_rad;
  }
  return simulate(sc);
}

std::string mean_sd_text(const eval::ErrorStats& e) { return table_number(e.mean_mm) + " ± " + table_number(e.std_mm); }

}  // namespace

std::string table_number(double v) {
  if (!std::isfinite(v)) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

MethodErrors method_errors(const std::vector<TruthSample>& truth, const MethodTracks& tracks) {
  MethodErrors out;
  // Only the lumen statistics are used, which do not depend on the frame.
  for (const auto& [name, tr] : tracks) out[name] = eval::evaluate_track(truth, tr, eval::TrackFrame::kBelt, nullptr).lumen;
  return out;
}

BenchRow mean_sd_row(BenchRow row, const MethodErrors& errors) {
  for (const auto& [name, e] : errors) row.value[name] = mean_sd_text(e);
  return row;
}

BenchRow mean_row(BenchRow row, const MethodErrors& errors) {
  for (const auto& [name, e] : errors) row.value[name] = table_number(e.mean_mm);
  return row;
}

BenchRow pooled_mean_row(BenchRow row, const std::vector<MethodErrors>& runs) {
  std::map<std::string, double> sum;
  std::map<std::string, std::size_t> n;
  for (const auto& run : runs) {
    for (const auto& [name, e] : run) {
      n[name] += e.n;
      if (e.n > 0) sum[name] += e.mean_mm * static_cast<double>(e.n);
    }
  }
  for (const auto& [name, count] : n) {
    row.value[name] = table_number(count > 0 ? sum[name] / static_cast<double>(count) : eval::kNaN);
  }
  return row;
}

BenchRow reduction_row(BenchRow row, const std::vector<MethodErrors>& runs, const std::string& reference) {
  std::map<std::string, double> sum;
  for (const auto& run : runs) {
    for (const auto& [name, e] : run) sum[name] += e.mean_mm;
  }
  const double ref = sum.count(reference) != 0 ? sum[reference] : eval::kNaN;
  for (const auto& [name, e] : sum) {
    const double reduction = kPercent * (1.0 - e / ref);
    row.value[name] = table_number(e / static_cast<double>(runs.size())) + " (" + table_number(reduction) + " %)";
  }
  return row;
}

ZShift z_shift(const std::vector<TrackSample>& track, double before_s, double after_s) {
  double z0 = eval::kNaN;
  ZShift z;
  z.net_mm = eval::kNaN;
  for (const auto& t : track) {
    if (t.t_s <= before_s) z0 = t.p_m.z();
    if (t.t_s > before_s && t.t_s <= after_s && std::isfinite(z0)) {
      z.peak_mm = std::max(z.peak_mm, std::abs(t.p_m.z() - z0) * kMm);
      z.net_mm = (t.p_m.z() - z0) * kMm;
    }
  }
  return z;
}

BenchResult run_thesis_bench(const BenchOptions& o) {
  register_method2_localizers();  // idempotent: the bench's own columns are always there
  BenchResult r;
  r.methods = kMethod2Columns;
  for (const auto& e : o.extra_methods) r.methods.push_back(e);
  Localizers localizers;  // looked up before the first simulation, so an unknown method fails at once
  for (const auto& m : r.methods) localizers.emplace_back(m, localizer(m, o.arith));
  std::filesystem::create_directories(o.out_dir);
  const std::vector<std::string> tracks = {"tracks_3d_1", "tracks_3d_2", "tracks_3d_3", "tracks_3d_4"};
  const std::vector<int> speeds_mm_s = {5, 10, 20, 30, 40, 50, 60, 70};
  const std::vector<std::string> belts = {"belt_motion_1", "belt_motion_2", "belt_motion_3"};
  const double steps = 1 + tracks.size() + speeds_mm_s.size() + 1 + belts.size() + 1;
  double done = 0;
  auto tick = [&](const std::string& what) {
    if (o.progress) o.progress(done / steps, what);
    done += 1;
  };
  r.camera = load_file(o, tracks.front()).camera;

  // Stationary 60 s (Fig 6.4).
  {
    tick("stationary_60s");
    const RunData run = simulate_file(o, "stationary_60s");
    const MethodTracks m = run_methods(run, localizers, o.config);
    write_tracks_csv(o.out_dir + "/track_stationary_60s.csv", run, m);
    r.rows.push_back(mean_sd_row({"stationary 60 s (Fig 6.4)", "error mean ± sd, mm",
                                  "magnetic 1.82 ± 0.86; MagnetOFuse 0.84 ± 0.25", {}},
                                 method_errors(run.truth, m)));
  }
  // Tracks (Fig 6.5, 6.6); the first one also carries the alpha study (Fig 6.1-6.3).
  std::vector<MethodErrors> track_errors;
  RunData first_track;
  for (const auto& name : tracks) {
    tick(name);
    RunData run = simulate_file(o, name);
    const MethodTracks m = run_methods(run, localizers, o.config);
    write_tracks_csv(o.out_dir + "/track_" + name + ".csv", run, m);
    track_errors.push_back(method_errors(run.truth, m));
    r.rows.push_back(mean_row({"track " + name.substr(7), "mean error, mm", "", {}}, track_errors.back()));
    if (name == tracks.front()) first_track = std::move(run);
  }
  r.rows.push_back(pooled_mean_row(
      {"tracks, all four (Fig 6.6)", "mean error, mm", "magnetic 5.5; odometry 8.2; MagnetOFuse 3.5", {}}, track_errors));
  // Speed against error (Table 6.1).
  {
    std::ostringstream sp;
    sp << "speed_mm_s,method,mean_mm\n";
    MethodErrors lo;
    MethodErrors hi;
    for (int v : speeds_mm_s) {
      const std::string name = "speed_" + std::to_string(v) + "mm_s";
      tick(name);
      const RunData run = simulate_file(o, name);
      const MethodErrors e = method_errors(run.truth, run_methods(run, localizers, o.config));
      for (const auto& [mn, s] : e) sp << v << ',' << mn << ',' << s.mean_mm << '\n';
      if (v == speeds_mm_s.front()) lo = e;
      if (v == speeds_mm_s.back()) hi = e;
    }
    r.rows.push_back(mean_row({"speed 0.5 cm/s (Table 6.1)", "mean error, mm", "magnetic 3.8; MagnetOFuse 1.2", {}}, lo));
    r.rows.push_back(mean_row({"speed 7 cm/s (Table 6.1)", "mean error, mm", "magnetic 5.5; MagnetOFuse 3.5", {}}, hi));
    io::write_file_atomic(o.out_dir + "/speed.csv", sp.str());
  }
  // Gut motion: 4 cm up, 2 cm back (Fig 6.7). The lumen does not move; what the estimate keeps of the
  // body-frame shift is error. Peak and final estimated z offset from the start, mm.
  {
    tick("gut_motion_shift");
    const RunData run = simulate_file(o, "gut_motion_shift");
    const MethodTracks m = run_methods(run, localizers, o.config);
    write_tracks_csv(o.out_dir + "/track_gut_motion_shift.csv", run, m);
    BenchRow row{"gut moves 4 cm up, 2 cm down (Fig 6.7)", "peak / net z shift of the estimate, mm",
                 "MagnetOFuse keeps only the net 2 cm (≈ 20 mm net)", {}};
    constexpr double kBefore_s = 3.5, kAfter_s = 15.5;  // gut shift from 4 s to 16 s, stationary capsule
    for (const auto& [mn, tr] : m) {
      const ZShift z = z_shift(tr, kBefore_s, kAfter_s);
      row.value[mn] = table_number(z.peak_mm) + " / " + table_number(z.net_mm);
    }
    r.rows.push_back(row);
  }
  // Belt moves on the abdomen (Fig 6.8): error reduction of each method against magnetic only.
  {
    std::vector<MethodErrors> errors;
    for (const auto& name : belts) {
      tick(name);
      const RunData run = simulate_file(o, name);
      const MethodTracks m = run_methods(run, localizers, o.config);
      if (name == belts.front()) write_tracks_csv(o.out_dir + "/track_" + name + ".csv", run, m);
      errors.push_back(method_errors(run.truth, m));
    }
    r.rows.push_back(reduction_row({"belt moves on the abdomen (Fig 6.8)", "mean error, mm (reduction vs magnetic)",
                                    "MagnetOFuse ≈ 70 % lower than magnetic", {}},
                                   errors, kMagnetic));
  }
  // Alpha study on the first track (Fig 6.1-6.3). A fixed alpha is alpha_min = alpha_max in [fusion],
  // so every case is the registry's magnetofuse under its own configuration.
  {
    tick("alpha study");
    struct Case {
      std::string label;
      double lo, hi;
    };
    const std::vector<Case> cases = {{"0.001", 0.001, 0.001}, {"0.01", 0.01, 0.01}, {"0.2", 0.2, 0.2},
                                     {"0.5", 0.5, 0.5},       {"0.7", 0.7, 0.7},   {"0.01-0.1", 0.01, 0.1},
                                     {"0.001-0.2", 0.001, 0.2}};
    std::ostringstream al;
    al << "label,alpha_min,alpha_max,mean_mm\n";
    BenchRow fixed{"alpha fixed 0.001 / 0.01 / 0.2 / 0.5 / 0.7 (Fig 6.1)", "MagnetOFuse mean error on track 1, mm",
                   "0.2 smooth and lowest; 0.001 drifts; 0.7 jittery", {}};
    BenchRow dyn{"alpha dynamic 0.01-0.1 / 0.001-0.2 (Fig 6.2-6.3)", "MagnetOFuse mean error on track 1, mm",
                 "alpha_min matters little in normal motion", {}};
    std::string fixed_txt, dyn_txt;
    const LocalizerEntry& fused_localizer = localizer(kFused, o.arith);
    for (const auto& c : cases) {
      Config cfg = o.config;
      cfg.fusion.alpha_min = c.lo;
      cfg.fusion.alpha_max = c.hi;
      const MethodTracks fused = {{kFused, localize(fused_localizer, first_track, cfg)}};
      const double e = method_errors(first_track.truth, fused).at(kFused).mean_mm;
      al << c.label << ',' << c.lo << ',' << c.hi << ',' << e << '\n';
      std::string& txt = c.lo == c.hi ? fixed_txt : dyn_txt;
      txt += (txt.empty() ? "" : " / ") + table_number(e);
    }
    io::write_file_atomic(o.out_dir + "/alpha.csv", al.str());
    fixed.value[kFused] = fixed_txt;
    dyn.value[kFused] = dyn_txt;
    r.rows.push_back(fixed);
    r.rows.push_back(dyn);
  }
  if (o.progress) o.progress(1.0, "done");
  return r;
}

std::string results_text(const BenchResult& r) {
  std::ostringstream s;
  char b[512];
  std::snprintf(b, sizeof b, "%-48s %-40s %-48s", "experiment", "metric", "thesis");
  s << b;
  for (const auto& m : r.methods) {
    std::snprintf(b, sizeof b, " %-22s", m.c_str());
    s << b;
  }
  s << '\n';
  for (const auto& row : r.rows) {
    std::snprintf(b, sizeof b, "%-48s %-40s %-48s", row.experiment.c_str(), row.metric.c_str(), row.thesis.c_str());
    s << b;
    for (const auto& m : r.methods) {
      const auto it = row.value.find(m);
      std::snprintf(b, sizeof b, " %-22s", it == row.value.end() ? "-" : it->second.c_str());
      s << b;
    }
    s << '\n';
  }
  return s.str();
}

std::string results_markdown(const BenchResult& r, const std::string& preamble) {
  std::ostringstream s;
  s << preamble << "\n| experiment | metric | thesis |";
  for (const auto& m : r.methods) s << ' ' << m << " |";
  s << "\n|---|---|---|";
  for (std::size_t i = 0; i < r.methods.size(); ++i) s << "---|";
  s << '\n';
  for (const auto& row : r.rows) {
    s << "| " << row.experiment << " | " << row.metric << " | " << row.thesis << " |";
    for (const auto& m : r.methods) {
      const auto it = row.value.find(m);
      s << ' ' << (it == row.value.end() ? "–" : it->second) << " |";
    }
    s << '\n';
  }
  return s.str();
}

}  // namespace wf::golden::fusion
