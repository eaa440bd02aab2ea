#include "golden/experiments/bench/thesis_bench.hpp"

#include "golden/algorithms/fusion/register.hpp"
#include "golden/algorithms/method1/calibration.hpp"
#include "golden/algorithms/method1/register.hpp"
#include "golden/common/config/load.hpp"
#include "golden/algorithms/localize/registry.hpp"
#include "golden/common/io/atomic_file.hpp"
#include "golden/common/io/sha256.hpp"
#include "golden/common/records/units.hpp"
#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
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
  Scenario sc = load_scenario(p);
  if (!o.overlay_text.empty()) apply_scenario_overlay(sc, o.overlay_text, o.overlay_source);
  return sc;
}

// The scenario `name` with seed index k (its own seed + k; on its own devices, or with device_per_seed on its
// device seed + k), checked to use the capsule its experiment needs.
RunData simulate_file(const BenchOptions& o, const std::string& name, int k, CapsuleKind kind) {
  Scenario sc = load_file(o, name);
  if (sc.capsule.kind != kind)
    throw std::runtime_error("bench thesis: scenario " + name + " must use the " +
                             (kind == CapsuleKind::kMethod1 ? "method1" : "method2") + " capsule ([capsule] kind)");
  const auto step = static_cast<std::uint64_t>(k);
  if (o.device_per_seed) sc.info.device_seed = sc.info.device_seed.value_or(sc.info.seed) + step;
  return simulate(sc, sc.info.seed + step);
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
  std::map<std::string, bool> names;
  for (const auto& run : runs) {
    for (const auto& [name, e] : run) names[name] = true;
  }
  for (const auto& [name, present] : names) row.value[name] = table_number(pooled_mean(runs, name));
  return row;
}

BenchRow reduction_row(BenchRow row, const std::vector<MethodErrors>& runs, const std::string& reference) {
  const double ref = mean_of_means(runs, reference);
  for (const auto& [name, e] : runs.front()) {
    const double m = mean_of_means(runs, name);
    row.value[name] = table_number(m) + " (" + table_number(reduction_pct(m, ref)) + " %)";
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

std::string_view role_name(Role r) { return r == Role::kFit ? "fit" : "prediction"; }

ResultRow thesis_reference(const std::string& experiment, const std::string& method, const std::string& metric) {
  struct Ref {
    const char* experiment;
    const char* method;
    const char* metric;
    double thesis;
    Role role;
    const char* source;
  };
  // The thesis's numbers (Fig 4.4, 4.7, 6.4, 6.6, 6.8, Table 6.1). The fit set (docs/results.md): stationary
  // magnetic mean and sd, Table 6.1 magnetic at 0.5 and 7 cm/s, Method 1 lines 15 and 60 cm, odometry on
  // the tracks. Everything else is a prediction.
  static const Ref kRefs[] = {
      {"stationary_60s", "magnetic", "error_mean_mm", 1.82, Role::kFit, "Fig 6.4"},
      {"stationary_60s", "magnetic", "error_sd_mm", 0.86, Role::kFit, "Fig 6.4"},
      {"stationary_60s", "magnetofuse", "error_mean_mm", 0.84, Role::kPrediction, "Fig 6.4"},
      {"stationary_60s", "magnetofuse", "error_sd_mm", 0.25, Role::kPrediction, "Fig 6.4"},
      {"tracks_mean", "magnetic", "error_mean_mm", 5.5, Role::kPrediction, "Fig 6.6"},
      {"tracks_mean", "odometry-mag", "error_mean_mm", 8.2, Role::kFit, "Fig 6.6"},
      {"tracks_mean", "magnetofuse", "error_mean_mm", 3.5, Role::kPrediction, "Fig 6.6"},
      {"speed_5mm_s", "magnetic", "error_mean_mm", 3.8, Role::kFit, "Table 6.1"},
      {"speed_10mm_s", "magnetic", "error_mean_mm", 4.8, Role::kPrediction, "Table 6.1"},
      {"speed_20mm_s", "magnetic", "error_mean_mm", 5.2, Role::kPrediction, "Table 6.1"},
      {"speed_30mm_s", "magnetic", "error_mean_mm", 5.5, Role::kPrediction, "Table 6.1"},
      {"speed_40mm_s", "magnetic", "error_mean_mm", 5.5, Role::kPrediction, "Table 6.1"},
      {"speed_50mm_s", "magnetic", "error_mean_mm", 5.5, Role::kPrediction, "Table 6.1"},
      {"speed_60mm_s", "magnetic", "error_mean_mm", 5.5, Role::kPrediction, "Table 6.1"},
      {"speed_70mm_s", "magnetic", "error_mean_mm", 5.5, Role::kFit, "Table 6.1"},
      {"speed_5mm_s", "magnetofuse", "error_mean_mm", 1.2, Role::kPrediction, "Table 6.1"},
      {"speed_10mm_s", "magnetofuse", "error_mean_mm", 1.2, Role::kPrediction, "Table 6.1"},
      {"speed_20mm_s", "magnetofuse", "error_mean_mm", 1.5, Role::kPrediction, "Table 6.1"},
      {"speed_30mm_s", "magnetofuse", "error_mean_mm", 2.5, Role::kPrediction, "Table 6.1"},
      {"speed_40mm_s", "magnetofuse", "error_mean_mm", 2.7, Role::kPrediction, "Table 6.1"},
      {"speed_50mm_s", "magnetofuse", "error_mean_mm", 3.4, Role::kPrediction, "Table 6.1"},
      {"speed_60mm_s", "magnetofuse", "error_mean_mm", 3.5, Role::kPrediction, "Table 6.1"},
      {"speed_70mm_s", "magnetofuse", "error_mean_mm", 3.5, Role::kPrediction, "Table 6.1"},
      {"belt_motion", "magnetofuse", "reduction_pct", 70.0, Role::kPrediction, "Fig 6.8"},
      {"m1_line_150mm", "odometry-imu", "distance_error_pct", 3.0, Role::kFit, "Fig 4.4"},
      {"m1_line_300mm", "odometry-imu", "distance_error_pct", 3.1, Role::kPrediction, "Fig 4.4"},
      {"m1_line_600mm", "odometry-imu", "distance_error_pct", 3.71, Role::kFit, "Fig 4.4"},
      {"m1_peristalsis_150mm", "odometry-imu", "distance_error_pct", 7.4, Role::kPrediction, "Fig 4.7"},
  };
  ResultRow r;
  r.experiment = experiment;
  r.method = method;
  r.metric = metric;
  for (const Ref& ref : kRefs) {
    if (experiment == ref.experiment && method == ref.method && metric == ref.metric) {
      r.thesis = ref.thesis;
      r.role = ref.role;
      r.source = ref.source;
    }
  }
  return r;
}

namespace {

// The rows of a bench in the order they are first added; one value per seed is appended to each.
class Rows {
 public:
  void add(const std::string& experiment, const std::string& method, const std::string& metric, double v) {
    const std::string key = experiment + '\n' + method + '\n' + metric;
    auto it = index_.find(key);
    if (it == index_.end()) {
      it = index_.emplace(key, rows_.size()).first;
      rows_.push_back(thesis_reference(experiment, method, metric));
    }
    rows_[it->second].values.push_back(v);
  }
  std::vector<ResultRow> finish() {
    for (auto& r : rows_) r.summary = eval::summarize_seeds(r.values);
    return std::move(rows_);
  }
  /// The rows with their values and no summary (one seed job's part of a bench).
  std::vector<ResultRow> raw() { return std::move(rows_); }

 private:
  std::vector<ResultRow> rows_;
  std::map<std::string, std::size_t> index_;
};

constexpr const char* kErrorMean = "error_mean_mm";
constexpr const char* kErrorSd = "error_sd_mm";
constexpr const char* kReduction = "reduction_pct";
constexpr const char* kDistanceError = "distance_error_pct";

// Method 1's configuration for one run, with the IMU calibration `wcefuse calibrate` fits on the
// calib_rotation run of the same seed index (of the same device, checked by the caller): the estimate starts at the first lumen truth point in the
// AHRS's earth frame turned by the magnetic declination (docs/method1.md, "Output frame").
Config method1_config(const Config& base, const CalibrationConfig& calibration, const RunData& run,
                      double declination_rad) {
  Config c = base;
  c.calibration = calibration;
  const Vec3 p0 = run.truth.front().p_lumen_m * kMm;
  c.odometry.start_position_mm = {p0.x(), p0.y(), p0.z()};
  c.odometry.frame_yaw_deg = declination_rad * units::kRadToDeg;
  return c;
}

}  // namespace

// Pooled mean over every sample of every run (runs weighted by their matched samples), mm.
double pooled_mean(const std::vector<MethodErrors>& runs, const std::string& method) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& run : runs) {
    const auto it = run.find(method);
    if (it == run.end() || it->second.n == 0) continue;
    sum += it->second.mean_mm * static_cast<double>(it->second.n);
    n += it->second.n;
  }
  return n > 0 ? sum / static_cast<double>(n) : eval::kNaN;
}

// Mean of the per-run means, mm.
double mean_of_means(const std::vector<MethodErrors>& runs, const std::string& method) {
  double sum = 0.0;
  for (const auto& run : runs) sum += run.at(method).mean_mm;
  return sum / static_cast<double>(runs.size());
}

// Distance error of a Method 1 run (golden/eval's: final lumen error over the net truth displacement), %.
double distance_error_pct(const std::vector<TruthSample>& truth, const std::vector<TrackSample>& track) {
  return eval::evaluate_track(truth, track, eval::TrackFrame::kLumen, nullptr).distance_error_pct;
}

double reduction_pct(double error, double reference) { return kPercent * (1.0 - error / reference); }

namespace {

// The scenarios of the bench's experiments (each run on every seed).
const std::vector<std::string> kTracks = {"tracks_3d_1", "tracks_3d_2", "tracks_3d_3", "tracks_3d_4"};
const std::vector<std::string> kBelts = {"belt_motion_1", "belt_motion_2", "belt_motion_3"};
constexpr const char* kStationary = "stationary_60s";
constexpr const char* kGutMotion = "gut_motion_shift";
constexpr const char* kCalibration = "calib_rotation";  // Method 1's IMU calibration run
constexpr const char* kSpeedPrefix = "speed_";
constexpr const char* kSpeedSuffix = "mm_s";

// One Method 1 experiment: its scenario, its results.json name, whether it is in the fit set.
struct M1 {
  const char* scenario;
  const char* experiment;
  bool fit;
};
const std::vector<M1> kM1All = {{"line_150mm", "m1_line_150mm", true},
                                {"line_300mm", "m1_line_300mm", false},
                                {"line_600mm", "m1_line_600mm", true},
                                {"peristalsis_150mm", "m1_peristalsis_150mm", false},
                                {"relative_motion_m1", "m1_relative_motion", false}};

std::vector<int> speeds_of(const BenchOptions& o) {
  return o.fit_set_only ? std::vector<int>{5, 70} : std::vector<int>{5, 10, 20, 30, 40, 50, 60, 70};
}

std::string speed_scenario(int v) { return kSpeedPrefix + std::to_string(v) + kSpeedSuffix; }

std::vector<M1> m1_of(const BenchOptions& o) {
  std::vector<M1> m1;
  for (const auto& x : kM1All) {
    if (!o.fit_set_only || x.fit) m1.push_back(x);
  }
  return m1;
}

// The column order of the text table.
std::vector<std::string> bench_methods(const BenchOptions& o) {
  std::vector<std::string> methods = kMethod2Columns;
  for (const auto& e : o.extra_methods) methods.push_back(e);
  methods.push_back(kMethod1Column);
  return methods;
}

// Writes the tables of the plots that summarize over the seeds (speed.csv, method1.csv, alpha.csv).
void write_summary_csvs(const BenchOptions& o, const BenchResult& r);

}  // namespace

std::vector<std::string> bench_scenarios(const BenchOptions& o) {
  std::vector<std::string> names = {kStationary};
  names.insert(names.end(), kTracks.begin(), kTracks.end());
  for (int v : speeds_of(o)) names.push_back(speed_scenario(v));
  names.push_back(kCalibration);
  for (const auto& x : m1_of(o)) names.emplace_back(x.scenario);
  if (!o.fit_set_only) {
    names.emplace_back(kGutMotion);
    names.insert(names.end(), kBelts.begin(), kBelts.end());
  }
  return names;
}

BenchResult run_thesis_bench(const BenchOptions& o) {
  BenchResult r = merge_bench_seeds(o, {run_bench_seeds(o)});
  if (o.progress) o.progress(1.0, "done");
  return r;
}

BenchResult run_bench_seeds(const BenchOptions& o) {
  if (o.seeds < 1) throw std::runtime_error("bench thesis: --seeds must be at least 1");
  if (o.first_seed < 0) throw std::runtime_error("bench thesis: the first seed index must be at least 0");
  register_method2_localizers();  // idempotent: the bench's own columns are always there
  register_method1_localizers();
  BenchResult r;
  r.seeds = o.seeds;
  r.methods = bench_methods(o);
  Localizers localizers;  // looked up before the first simulation, so an unknown method fails at once
  const auto wanted = [](const std::vector<std::string>& only, const std::string& name) {
    return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
  };
  const auto run_scenario = [&](const std::string& name) { return wanted(o.only_scenarios, name); };
  for (const auto& m : r.methods) {
    if (m != kMethod1Column && wanted(o.only_methods, m)) localizers.emplace_back(m, localizer(m, o.arith));
  }
  const LocalizerEntry& method1 = localizer(kMethod1Column, o.arith);
  const bool csv = !o.out_dir.empty();
  if (csv) std::filesystem::create_directories(o.out_dir);
  const bool all = !o.fit_set_only;
  const std::vector<std::string>& tracks = kTracks;
  const std::vector<int> speeds_mm_s = speeds_of(o);
  const std::vector<std::string>& belts = kBelts;
  const std::vector<M1> m1 = m1_of(o);
  const double per_seed = 2.0 + static_cast<double>(tracks.size() + speeds_mm_s.size() + m1.size()) +
                          (all ? 1.0 + static_cast<double>(belts.size()) + 1.0 : 0.0);
  const double steps = per_seed * o.seeds;
  double done = 0;
  auto tick = [&](const std::string& what, int k) {
    if (o.progress) o.progress(done / steps, what + (o.seeds > 1 ? " seed +" + std::to_string(k) : ""));
    done += 1;
  };
  r.camera = load_file(o, tracks.front()).camera;
  Rows rows;
  const auto mag_errors = [&](const std::string& experiment, const MethodErrors& e) {
    for (const auto& [mn, st] : e) rows.add(experiment, mn, kErrorMean, st.mean_mm);
  };

  for (int k = o.first_seed; k < o.first_seed + o.seeds; ++k) {
    const bool first = k == 0;  // the plots' track CSVs are the first seed's
    // Stationary 60 s (Fig 6.4).
    if (run_scenario(kStationary)) {
      tick(kStationary, k);
      const RunData run = simulate_file(o, kStationary, k, CapsuleKind::kMethod2);
      const MethodTracks m = run_methods(run, localizers, o.config);
      if (csv && first) write_tracks_csv(o.out_dir + "/track_" + std::string(kStationary) + ".csv", run, m);
      for (const auto& [mn, st] : method_errors(run.truth, m)) {
        rows.add(kStationary, mn, kErrorMean, st.mean_mm);
        rows.add(kStationary, mn, kErrorSd, st.std_mm);
      }
    }
    // Tracks (Fig 6.5, 6.6); the first one also carries the alpha study (Fig 6.1-6.3, 5.12).
    std::vector<MethodErrors> track_errors;
    RunData first_track;
    for (const auto& name : tracks) {
      if (!run_scenario(name)) continue;
      tick(name, k);
      RunData run = simulate_file(o, name, k, CapsuleKind::kMethod2);
      const MethodTracks m = run_methods(run, localizers, o.config);
      if (csv && first) write_tracks_csv(o.out_dir + "/track_" + name + ".csv", run, m);
      track_errors.push_back(method_errors(run.truth, m));
      if (all) mag_errors(name, track_errors.back());
      if (name == tracks.front()) first_track = std::move(run);
    }
    for (const auto& [mn, e] : localizers) {
      if (!track_errors.empty()) rows.add("tracks_mean", mn, kErrorMean, pooled_mean(track_errors, mn));
    }
    // Speed against error (Table 6.1).
    for (int v : speeds_mm_s) {
      const std::string name = speed_scenario(v);
      if (!run_scenario(name)) continue;
      tick(name, k);
      const RunData run = simulate_file(o, name, k, CapsuleKind::kMethod2);
      const MethodErrors e = method_errors(run.truth, run_methods(run, localizers, o.config));
      mag_errors(name, e);
    }
    // Method 1 on the Method 1 capsule (Fig 4.4, 4.7, 4.8): distance error of the net displacement.
    std::optional<CalibrationConfig> imu_calibration;
    std::uint64_t calibrated_device = 0;  // the device seed of the run it was fitted on
    for (const auto& x : m1) {
      if (!run_scenario(x.scenario) || !wanted(o.only_methods, kMethod1Column)) continue;
      if (!imu_calibration) {
        // The thesis calibrated its Method 1 capsule (eq 3.3) before the experiments; so does the bench.
        tick(kCalibration, k);
        const RunData calib_run = simulate_file(o, kCalibration, k, CapsuleKind::kMethod1);
        imu_calibration = method1::calibrate_run(calib_run, 0.0);
        calibrated_device = calib_run.device_seed;
        // The chip calibrates the accelerometer by an offset only (host/chip_driver).
        if (method1.arith != kFloat) method1::accel_offset_only(*imu_calibration);
      }
      tick(x.scenario, k);
      const Scenario sc = load_file(o, x.scenario);
      const RunData run = simulate_file(o, x.scenario, k, CapsuleKind::kMethod1);
      // As `wcefuse localize`: a calibration of another capsule is an error, not a silent wrong correction.
      if (const std::string why = calibration_device_mismatch(calibrated_device, run.device_seed); !why.empty())
        throw std::runtime_error(std::string("bench thesis: ") + x.scenario + ": " + why);
      const Config cfg = method1_config(o.config, *imu_calibration, run, sc.ambient.declination_rad);
      const MethodTracks m = {{kMethod1Column, localize(method1, run, cfg)}};
      if (csv && first) write_tracks_csv(o.out_dir + "/track_" + x.experiment + ".csv", run, m);
      const auto& tr = m.at(kMethod1Column);
      rows.add(x.experiment, kMethod1Column, kErrorMean, method_errors(run.truth, m).at(kMethod1Column).mean_mm);
      const bool still = run.truth.back().path_length_m <= 0.0;
      if (!still) rows.add(x.experiment, kMethod1Column, kDistanceError, distance_error_pct(run.truth, tr));
    }
    if (!all) continue;
    // Gut motion: 4 cm up, 2 cm back (Fig 6.7). The lumen does not move; what the estimate keeps of the
    // body-frame shift is error.
    {
      tick(kGutMotion, k);
      const RunData run = simulate_file(o, kGutMotion, k, CapsuleKind::kMethod2);
      const MethodTracks m = run_methods(run, localizers, o.config);
      if (csv && first) write_tracks_csv(o.out_dir + "/track_" + std::string(kGutMotion) + ".csv", run, m);
      mag_errors(kGutMotion, method_errors(run.truth, m));
    }
    // Belt moves on the abdomen (Fig 6.8): error reduction of each method against magnetic only.
    {
      std::vector<MethodErrors> errors;
      for (const auto& name : belts) {
        tick(name, k);
        const RunData run = simulate_file(o, name, k, CapsuleKind::kMethod2);
        const MethodTracks m = run_methods(run, localizers, o.config);
        if (csv && first && name == belts.front()) write_tracks_csv(o.out_dir + "/track_" + name + ".csv", run, m);
        errors.push_back(method_errors(run.truth, m));
      }
      const double ref = mean_of_means(errors, kMagnetic);
      for (const auto& [mn, st] : errors.front()) {
        const double e = mean_of_means(errors, mn);
        rows.add("belt_motion", mn, kErrorMean, e);
        if (mn != kMagnetic) rows.add("belt_motion", mn, kReduction, reduction_pct(e, ref));
      }
    }
    // Alpha study on the first track (Fig 6.1-6.3 with the text's 0.001-0.2, Fig 5.12's 0.01 / 0.1).
    // A fixed alpha is alpha_min = alpha_max in [fusion], so every case is the registry's magnetofuse
    // under its own configuration.
    {
      tick("alpha study", k);
      struct Case {
        std::string label;
        double lo, hi;
      };
      const std::vector<Case> cases = {{"0.001", 0.001, 0.001}, {"0.01", 0.01, 0.01},   {"0.1", 0.1, 0.1},
                                       {"0.2", 0.2, 0.2},       {"0.5", 0.5, 0.5},     {"0.7", 0.7, 0.7},
                                       {"0.01-0.1", 0.01, 0.1}, {"0.001-0.2", 0.001, 0.2}};
      const LocalizerEntry& fused_localizer = localizer(kFused, o.arith);
      for (const auto& c : cases) {
        Config cfg = o.config;
        cfg.fusion.alpha_min = c.lo;
        cfg.fusion.alpha_max = c.hi;
        const MethodTracks fused = {{kFused, localize(fused_localizer, first_track, cfg)}};
        const double e = method_errors(first_track.truth, fused).at(kFused).mean_mm;
        const std::string exp = (c.lo == c.hi ? "alpha_fixed_" : "alpha_dynamic_") + c.label;
        rows.add(exp, kFused, kErrorMean, e);
      }
    }
  }
  r.rows = rows.raw();
  return r;
}

BenchResult merge_bench_seeds(const BenchOptions& o, const std::vector<BenchResult>& parts) {
  BenchResult r;
  r.methods = bench_methods(o);
  r.seeds = 0;
  Rows rows;
  // In seed order, each part's rows in its order: the rows come out in the order the one-process loop
  // adds them, with their values in seed order.
  for (const BenchResult& part : parts) {
    r.seeds += part.seeds;
    for (const ResultRow& row : part.rows) {
      for (const double v : row.values) rows.add(row.experiment, row.method, row.metric, v);
    }
  }
  r.camera = load_file(o, kTracks.front()).camera;
  r.rows = rows.finish();
  if (!o.out_dir.empty()) write_summary_csvs(o, r);
  return r;
}

namespace {

void write_summary_csvs(const BenchOptions& o, const BenchResult& r) {
  std::filesystem::create_directories(o.out_dir);
  // speed -> method -> the speed's error_mean_mm row (its summary over the seeds).
  std::map<int, std::map<std::string, const ResultRow*>> speed_rows;
  for (int v : speeds_of(o)) {
    for (const auto& row : r.rows) {
      if (row.experiment == speed_scenario(v) && row.metric == kErrorMean) speed_rows[v][row.method] = &row;
    }
  }
  std::ostringstream sp;
  sp << "speed_mm_s,method,mean_mm,ci95_mm\n";
  for (const auto& [v, per] : speed_rows) {
    for (const auto& [mn, row] : per) {
      sp << v << ',' << mn << ',' << row->summary.mean << ',' << row->summary.ci95 << '\n';
    }
  }
  io::write_file_atomic(o.out_dir + "/speed.csv", sp.str());
  std::ostringstream m1csv;
  m1csv << "experiment,thesis_pct,mean_pct,ci95_pct\n";
  for (const auto& row : r.rows) {
    if (row.metric == kDistanceError)
      m1csv << row.experiment << ',' << row.thesis << ',' << row.summary.mean << ',' << row.summary.ci95 << '\n';
  }
  io::write_file_atomic(o.out_dir + "/method1.csv", m1csv.str());
  if (!o.fit_set_only) {
    std::ostringstream al;
    al << "label,alpha_min,alpha_max,mean_mm,ci95_mm\n";
    for (const auto& row : r.rows) {
      if (row.experiment.rfind("alpha_", 0) != 0) continue;
      const bool fixed = row.experiment.rfind("alpha_fixed_", 0) == 0;
      const std::string label = row.experiment.substr(fixed ? 12 : 14);
      const auto dash = label.find('-');
      const std::string lo = fixed ? label : label.substr(0, dash);
      const std::string hi = fixed ? label : label.substr(dash + 1);
      al << label << ',' << lo << ',' << hi << ',' << row.summary.mean << ',' << row.summary.ci95 << '\n';
    }
    io::write_file_atomic(o.out_dir + "/alpha.csv", al.str());
  }
}

}  // namespace

namespace {
// "mean ± ci95" of a row, or the mean alone for one seed.
std::string summary_text(const ResultRow& row) {
  if (row.values.size() < 2 || !std::isfinite(row.summary.ci95)) return table_number(row.summary.mean);
  return table_number(row.summary.mean) + " ± " + table_number(row.summary.ci95);
}
}  // namespace

std::string results_text(const BenchResult& r) {
  std::ostringstream s;
  char b[512];
  std::snprintf(b, sizeof b, "%-24s %-14s %-19s %-10s %-9s %-18s %s\n", "experiment", "method", "metric", "role",
                "thesis", "ours (mean ± 95 %)", "source");
  s << b;
  for (const auto& row : r.rows) {
    std::snprintf(b, sizeof b, "%-24s %-14s %-19s %-10s %-9s %-18s %s\n", row.experiment.c_str(), row.method.c_str(),
                  row.metric.c_str(), std::string(role_name(row.role)).c_str(),
                  std::isfinite(row.thesis) ? table_number(row.thesis).c_str() : "-", summary_text(row).c_str(),
                  row.source.c_str());
    s << b;
  }
  return s.str();
}

std::string results_markdown(const BenchResult& r, const std::string& preamble) {
  std::ostringstream s;
  s << preamble;
  for (const Role role : {Role::kFit, Role::kPrediction}) {
    s << "\n## " << (role == Role::kFit ? "Fit set (the testbed's parameters were chosen to match these)"
                                        : "Predictions (never tuned to)")
      << "\n\n| experiment | method | metric | thesis | ours: mean ± 95 % over " << r.seeds
      << (r.seeds == 1 ? " seed" : " seeds") << " | source |\n|---|---|---|---|---|---|\n";
    for (const auto& row : r.rows) {
      if (row.role != role) continue;
      s << "| " << row.experiment << " | " << row.method << " | " << row.metric << " | "
        << (std::isfinite(row.thesis) ? table_number(row.thesis) : "–") << " | " << summary_text(row) << " | "
        << (row.source.empty() ? "–" : row.source) << " |\n";
    }
  }
  return s.str();
}

std::string results_json(const BenchResult& r) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
  for (const auto& row : r.rows) {
    nlohmann::ordered_json j;
    j["experiment"] = row.experiment;
    j["method"] = row.method;
    j["metric"] = row.metric;
    j["mean"] = number(row.summary.mean);
    j["ci95"] = number(row.summary.ci95);
    j["thesis"] = number(row.thesis);
    j["role"] = std::string(role_name(row.role));
    out.push_back(std::move(j));
  }
  return out.dump(2) + "\n";
}

namespace {
constexpr const char* kSeedFormat = "wcefuse-bench-seed-1";  // the seed file's layout; bump when it changes

// A value of a seed file: a JSON number when finite, else "nan", "inf" or "-inf" (JSON has none of them),
// so the merge sees the very double the seed job computed.
nlohmann::ordered_json exact_number(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

std::optional<double> read_exact_number(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (!j.is_string()) return std::nullopt;
  const std::string s = j.get<std::string>();
  if (s == "nan") return eval::kNaN;
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  return std::nullopt;
}
}  // namespace

std::string bench_inputs_sha256(const BenchOptions& o, const std::string& program_sha256) {
  std::string text = std::string(kSeedFormat) + "\nprogram " + program_sha256 + "\narith " + o.arith +
                     "\nfit_set_only " + (o.fit_set_only ? "1" : "0") +
                     "\ndevice_per_seed " + (o.device_per_seed ? "1" : "0") + "\noverlay " + io::sha256_hex(o.overlay_text) + "\n";
  for (const auto& m : o.only_methods) text += "only_method " + m + "\n";
  for (const auto& m : o.only_scenarios) text += "only_scenario " + m + "\n";
  for (const auto& m : o.extra_methods) text += "extra_method " + m + "\n";
  for (const auto& name : bench_scenarios(o)) {
    (void)load_file(o, name);  // a missing or damaged scenario (or overlay) is named here, before any job runs
    text += "scenario " + name + " " + io::sha256_file(std::filesystem::path(o.scenarios_dir) / (name + ".toml")) + "\n";
  }
  return io::sha256_hex(text);
}

std::string seed_rows_json(const BenchResult& part, int seed_index, const std::string& inputs_sha256) {
  nlohmann::ordered_json j;
  j["format"] = kSeedFormat;
  j["inputs_sha256"] = inputs_sha256;
  j["seed_index"] = seed_index;
  j["seeds"] = part.seeds;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : part.rows) {
    nlohmann::ordered_json r;
    r["experiment"] = row.experiment;
    r["method"] = row.method;
    r["metric"] = row.metric;
    nlohmann::ordered_json values = nlohmann::ordered_json::array();
    for (const double v : row.values) values.push_back(exact_number(v));
    r["values"] = std::move(values);
    rows.push_back(std::move(r));
  }
  j["rows"] = std::move(rows);
  return j.dump(1) + "\n";
}

std::optional<BenchResult> read_seed_rows(const std::string& text, int seed_index, const std::string& inputs_sha256) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  const auto string_is = [&](const char* key, const std::string& want) {
    return j.contains(key) && j[key].is_string() && j[key].get<std::string>() == want;
  };
  if (!string_is("format", kSeedFormat) || !string_is("inputs_sha256", inputs_sha256)) return std::nullopt;
  if (!j.contains("seed_index") || !j["seed_index"].is_number_integer() || j["seed_index"].get<int>() != seed_index)
    return std::nullopt;
  if (!j.contains("seeds") || !j["seeds"].is_number_integer() || !j.contains("rows") || !j["rows"].is_array())
    return std::nullopt;
  BenchResult r;
  r.seeds = j["seeds"].get<int>();
  for (const auto& row : j["rows"]) {
    if (!row.is_object()) return std::nullopt;
    ResultRow out;
    for (const auto& [key, field] : {std::pair{"experiment", &out.experiment}, std::pair{"method", &out.method},
                                     std::pair{"metric", &out.metric}}) {
      if (!row.contains(key) || !row[key].is_string()) return std::nullopt;
      *field = row[key].get<std::string>();
    }
    if (!row.contains("values") || !row["values"].is_array()) return std::nullopt;
    for (const auto& v : row["values"]) {
      const std::optional<double> x = read_exact_number(v);
      if (!x) return std::nullopt;
      out.values.push_back(*x);
    }
    if (out.values.empty()) return std::nullopt;
    r.rows.push_back(std::move(out));
  }
  if (r.rows.empty()) return std::nullopt;
  return r;
}

}  // namespace wf::golden::fusion
