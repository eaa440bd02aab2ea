#include "golden/experiments/bench/thesis_bench.hpp"

#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace wf::golden::fusion {

namespace {

constexpr double kMm = 1e3;  // m -> mm
const char* const kMagnetic = "magnetic";
const char* const kFused = "magnetofuse";
const char* const kOdometry = "odometry-mag";

std::string fmt2(double v) {
  if (!std::isfinite(v)) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}
std::string fmt_pm(const ErrorStats& e) { return fmt2(e.mean_mm) + " ± " + fmt2(e.sd_mm); }

// Truth sample index of a track time (tracks are stamped at belt sample times).
std::size_t index_of(const RunData& run, double t_s) {
  const double k = std::round(t_s / run.sample_period_s);
  return k < 0 ? 0 : static_cast<std::size_t>(k);
}

// All methods on one run.
struct MethodTracks {
  std::map<std::string, std::vector<TrackSample>> track;
};

MethodTracks run_methods(const RunData& run, const BenchOptions& o) {
  MethodTracks m;
  const auto fixes = magnetic::localize_magnetic(run.belt, o.settings.magnetic, nullptr, nullptr);
  m.track[kMagnetic] = magnetic::fixes_to_track(fixes);
  std::vector<MagFix> mf;
  std::vector<std::size_t> at;
  fixes_for_fusion(fixes, &mf, &at);
  m.track[kFused] = fuse_track(run.belt, mf, at, o.settings.fusion, TrackKind::kMagnetOFuse);
  m.track[kOdometry] = fuse_track(run.belt, mf, at, o.settings.fusion, TrackKind::kOdometryMag);
  for (const auto& e : o.extra) m.track[e.name] = e.run(run);
  return m;
}

// Wide CSV for the plots: t, truth (lumen), each method (latest row at or before t), mm.
void write_tracks_csv(const std::string& path, const RunData& run, const MethodTracks& m) {
  std::ofstream f(path);
  f << "t_s,truth_x_mm,truth_y_mm,truth_z_mm";
  for (const auto& [name, tr] : m.track) f << ',' << name << "_x_mm," << name << "_y_mm," << name << "_z_mm";
  f << '\n';
  std::map<std::string, std::size_t> cursor;
  for (std::size_t k = 0; k < run.truth.size(); ++k) {
    const auto& t = run.truth[k];
    f << t.t_s << ',' << t.p_lumen_m.x() * kMm << ',' << t.p_lumen_m.y() * kMm << ',' << t.p_lumen_m.z() * kMm;
    for (const auto& [name, tr] : m.track) {
      std::size_t& c = cursor[name];
      while (c + 1 < tr.size() && tr[c + 1].t_s <= t.t_s + 1e-9) ++c;
      if (tr.empty() || tr[c].t_s > t.t_s + 1e-9) {
        f << ",,,";
      } else {
        f << ',' << tr[c].p_m.x() * kMm << ',' << tr[c].p_m.y() * kMm << ',' << tr[c].p_m.z() * kMm;
      }
    }
    f << '\n';
  }
}

RunData simulate_file(const BenchOptions& o, const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(o.scenarios_dir) / (name + ".toml");
  if (!std::filesystem::exists(p)) throw std::runtime_error("bench thesis: scenario file missing: " + p.string());
  Scenario sc = load_scenario(p);
  if (o.calibration.apply) {
    sc.belt.position_error_m = o.calibration.belt_position_error_m;
    sc.belt.noise_rms_T = o.calibration.belt_noise_rms_T;
    sc.belt.gain_error = o.calibration.belt_gain_error;
    sc.belt.misalignment_rad = o.calibration.belt_misalignment_rad;
  }
  return simulate(sc);
}

}  // namespace

ErrorStats track_error(const std::vector<TrackSample>& track, const RunData& run, double t_from_s) {
  ErrorStats e;
  double s = 0.0, s2 = 0.0;
  for (const auto& t : track) {
    if (t.t_s < t_from_s) continue;
    const std::size_t k = index_of(run, t.t_s);
    if (k >= run.truth.size()) continue;
    const double d = (t.p_m - run.truth[k].p_lumen_m).norm() * kMm;
    s += d;
    s2 += d * d;
    e.max_mm = std::max(e.max_mm, d);
    ++e.n;
  }
  if (e.n == 0) {
    e.mean_mm = e.sd_mm = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  e.mean_mm = s / e.n;
  e.sd_mm = std::sqrt(std::max(0.0, s2 / e.n - e.mean_mm * e.mean_mm));
  return e;
}

BenchResult run_thesis_bench(const BenchOptions& o) {
  BenchResult r;
  r.methods = {kMagnetic, kFused, kOdometry};
  for (const auto& e : o.extra) r.methods.push_back(e.name);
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

  // Stationary 60 s (Fig 6.4).
  {
    tick("stationary_60s");
    const RunData run = simulate_file(o, "stationary_60s");
    const MethodTracks m = run_methods(run, o);
    write_tracks_csv(o.out_dir + "/track_stationary_60s.csv", run, m);
    BenchRow row{"stationary 60 s (Fig 6.4)", "error mean ± sd, mm", "magnetic 1.82 ± 0.86; MagnetOFuse 0.84 ± 0.25", {}};
    for (const auto& [name, tr] : m.track) row.value[name] = fmt_pm(track_error(tr, run));
    r.rows.push_back(row);
  }
  // Tracks (Fig 6.5, 6.6); the first one also carries the alpha study (Fig 6.1-6.3).
  std::map<std::string, double> sum;
  std::map<std::string, int> cnt;
  RunData first_track;
  for (const auto& name : tracks) {
    tick(name);
    RunData run = simulate_file(o, name);
    const MethodTracks m = run_methods(run, o);
    write_tracks_csv(o.out_dir + "/track_" + name + ".csv", run, m);
    BenchRow row{"track " + name.substr(7), "mean error, mm", "", {}};
    for (const auto& [mn, tr] : m.track) {
      const ErrorStats e = track_error(tr, run);
      row.value[mn] = fmt2(e.mean_mm);
      sum[mn] += e.mean_mm * e.n;
      cnt[mn] += e.n;
    }
    r.rows.push_back(row);
    if (name == tracks.front()) first_track = std::move(run);
  }
  {
    BenchRow row{"tracks, all four (Fig 6.6)", "mean error, mm", "magnetic 5.5; odometry 8.2; MagnetOFuse 3.5", {}};
    for (const auto& [mn, s] : sum) row.value[mn] = fmt2(s / std::max(1, cnt[mn]));
    r.rows.push_back(row);
  }
  // Speed against error (Table 6.1).
  {
    std::ofstream sp(o.out_dir + "/speed.csv");
    sp << "speed_mm_s,method,mean_mm\n";
    BenchRow lo{"speed 0.5 cm/s (Table 6.1)", "mean error, mm", "magnetic 3.8; MagnetOFuse 1.2", {}};
    BenchRow hi{"speed 7 cm/s (Table 6.1)", "mean error, mm", "magnetic 5.5; MagnetOFuse 3.5", {}};
    for (int v : speeds_mm_s) {
      const std::string name = "speed_" + std::to_string(v) + "mm_s";
      tick(name);
      const RunData run = simulate_file(o, name);
      const MethodTracks m = run_methods(run, o);
      for (const auto& [mn, tr] : m.track) {
        const ErrorStats e = track_error(tr, run);
        sp << v << ',' << mn << ',' << e.mean_mm << '\n';
        if (v == speeds_mm_s.front()) lo.value[mn] = fmt2(e.mean_mm);
        if (v == speeds_mm_s.back()) hi.value[mn] = fmt2(e.mean_mm);
      }
    }
    r.rows.push_back(lo);
    r.rows.push_back(hi);
  }
  // Gut motion: 4 cm up, 2 cm back (Fig 6.7). The lumen does not move; what the estimate keeps of the
  // body-frame shift is error. Peak and final estimated z offset from the start, mm.
  {
    tick("gut_motion_shift");
    const RunData run = simulate_file(o, "gut_motion_shift");
    const MethodTracks m = run_methods(run, o);
    write_tracks_csv(o.out_dir + "/track_gut_motion_shift.csv", run, m);
    BenchRow row{"gut moves 4 cm up, 2 cm down (Fig 6.7)", "peak / net z shift of the estimate, mm",
                 "MagnetOFuse keeps only the net 2 cm (≈ 20 mm net)", {}};
    constexpr double kBefore_s = 3.5, kAfter_s = 15.5;  // gut shift from 4 s to 16 s, stationary capsule
    for (const auto& [mn, tr] : m.track) {
      double z0 = std::numeric_limits<double>::quiet_NaN(), zn = z0, peak = 0.0;
      for (const auto& t : tr) {
        if (t.t_s <= kBefore_s) z0 = t.p_m.z();
        if (t.t_s > kBefore_s && t.t_s <= kAfter_s && std::isfinite(z0)) {
          peak = std::max(peak, std::abs(t.p_m.z() - z0));
          zn = t.p_m.z() - z0;
        }
      }
      row.value[mn] = fmt2(peak * kMm) + " / " + fmt2(zn * kMm);
    }
    r.rows.push_back(row);
  }
  // Belt moves on the abdomen (Fig 6.8): error reduction of each method against magnetic only.
  {
    std::map<std::string, double> err;
    for (const auto& name : belts) {
      tick(name);
      const RunData run = simulate_file(o, name);
      const MethodTracks m = run_methods(run, o);
      if (name == belts.front()) write_tracks_csv(o.out_dir + "/track_" + name + ".csv", run, m);
      for (const auto& [mn, tr] : m.track) err[mn] += track_error(tr, run).mean_mm;
    }
    BenchRow row{"belt moves on the abdomen (Fig 6.8)", "mean error, mm (reduction vs magnetic)",
                 "MagnetOFuse ≈ 70 % lower than magnetic", {}};
    for (const auto& [mn, e] : err) {
      const double red = 100.0 * (1.0 - e / err[kMagnetic]);
      row.value[mn] = fmt2(e / static_cast<double>(belts.size())) + " (" + fmt2(red) + " %)";
    }
    r.rows.push_back(row);
  }
  // Alpha study on the first track (Fig 6.1-6.3).
  {
    tick("alpha study");
    const auto fixes = magnetic::localize_magnetic(first_track.belt, o.settings.magnetic, nullptr, nullptr);
    std::vector<MagFix> mf;
    std::vector<std::size_t> at;
    fixes_for_fusion(fixes, &mf, &at);
    struct Case {
      std::string label;
      double lo, hi;
    };
    const std::vector<Case> cases = {{"0.001", 0.001, 0.001}, {"0.01", 0.01, 0.01}, {"0.2", 0.2, 0.2},
                                     {"0.5", 0.5, 0.5},       {"0.7", 0.7, 0.7},   {"0.01-0.1", 0.01, 0.1},
                                     {"0.001-0.2", 0.001, 0.2}};
    std::ofstream al(o.out_dir + "/alpha.csv");
    al << "label,alpha_min,alpha_max,mean_mm\n";
    BenchRow fixed{"alpha fixed 0.001 / 0.01 / 0.2 / 0.5 / 0.7 (Fig 6.1)", "MagnetOFuse mean error on track 1, mm",
                   "0.2 smooth and lowest; 0.001 drifts; 0.7 jittery", {}};
    BenchRow dyn{"alpha dynamic 0.01-0.1 / 0.001-0.2 (Fig 6.2-6.3)", "MagnetOFuse mean error on track 1, mm",
                 "alpha_min matters little in normal motion", {}};
    std::string fixed_txt, dyn_txt;
    for (const auto& c : cases) {
      MagnetOFuseSettings fs = o.settings.fusion;
      fs.alpha_min = c.lo;
      fs.alpha_max = c.hi;
      const double e = track_error(fuse_track(first_track.belt, mf, at, fs, TrackKind::kMagnetOFuse), first_track).mean_mm;
      al << c.label << ',' << c.lo << ',' << c.hi << ',' << e << '\n';
      std::string& txt = c.lo == c.hi ? fixed_txt : dyn_txt;
      txt += (txt.empty() ? "" : " / ") + fmt2(e);
    }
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
