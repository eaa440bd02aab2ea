// Track evaluation: time matching, error statistics, drift, heading, disturbance windows.
#include "golden/experiments/eval/evaluate.hpp"

#include "golden/common/io/read_options.hpp"
#include "golden/common/io/run_dir.hpp"
#include "golden/common/io/track_csv.hpp"
#include "golden/common/io/truth_csv.hpp"
#include "golden/common/records/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace wf::golden::eval {
namespace {

namespace fs = std::filesystem;

constexpr double kMilli = units::kMmPerM;
constexpr double kPercent = units::kPercent;
constexpr double kMinNorm = 1e-9;                 // shorter heading vectors carry no direction
constexpr double kMinDistance_mm = 1e-6;          // no drift ratio below this distance travelled
constexpr double kHalf = 0.5;
constexpr double kSingleSampleTolerance_s = 1e-6;

// Running sums for mean, population std, RMS and max.
struct Accumulator {
  std::size_t n = 0;
  double sum = 0.0;
  double sum_sq = 0.0;
  double max = 0.0;
  void add(double e) {
    ++n;
    sum += e;
    sum_sq += e * e;
    max = std::max(max, e);
  }
  [[nodiscard]] double mean() const { return n == 0 ? kNaN : sum / static_cast<double>(n); }
  [[nodiscard]] ErrorStats stats() const {
    ErrorStats s;
    s.n = n;
    if (n == 0) return s;
    const double m = mean();
    s.mean_mm = m;
    s.rms_mm = std::sqrt(sum_sq / static_cast<double>(n));
    s.std_mm = std::sqrt(std::max(0.0, sum_sq / static_cast<double>(n) - m * m));
    s.max_mm = max;
    return s;
  }
  [[nodiscard]] AngleStats angle_stats() const {
    const ErrorStats e = stats();
    AngleStats a;
    a.n = e.n;
    a.mean_deg = e.mean_mm;
    a.rms_deg = e.rms_mm;
    a.max_deg = e.max_mm;
    return a;
  }
};

// Index of the truth sample matched to time t, or npos.
constexpr std::size_t npos = static_cast<std::size_t>(-1);

// Index of the sample of `ref` (times increasing) nearest to t within tol, or npos. Truth and
// reference tracks share this one matching rule.
template <typename Sample>
std::size_t match(const std::vector<Sample>& ref, double t, double tol) {
  const auto it = std::lower_bound(ref.begin(), ref.end(), t, [](const Sample& s, double v) { return s.t_s < v; });
  std::size_t best = npos;
  double best_dt = tol;
  const auto consider = [&](typename std::vector<Sample>::const_iterator c) {
    const double dt = std::fabs(c->t_s - t);
    if (dt <= best_dt) {
      best_dt = dt;
      best = static_cast<std::size_t>(c - ref.begin());
    }
  };
  if (it != ref.end()) consider(it);
  if (it != ref.begin()) consider(std::prev(it));
  return best;
}

template <typename Sample>
double tolerance(const std::vector<Sample>& ref, const EvalOptions& o) {
  if (o.time_tolerance_s > 0.0) return o.time_tolerance_s;
  if (ref.size() < 2) return kSingleSampleTolerance_s;
  return kHalf * (ref.back().t_s - ref.front().t_s) / static_cast<double>(ref.size() - 1);
}

// Maximal runs [first, last] of truth samples whose flag is set.
template <typename Flag>
std::vector<std::pair<std::size_t, std::size_t>> runs(const std::vector<TruthSample>& truth, Flag flag) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!flag(truth[i])) continue;
    if (!out.empty() && out.back().second + 1 == i) {
      out.back().second = i;
    } else {
      out.emplace_back(i, i);
    }
  }
  return out;
}

// Lumen-frame error of each matched track sample, keyed by truth index.
std::map<std::size_t, double> lumen_errors(const std::vector<TruthSample>& truth, const std::vector<TrackSample>& track,
                                           double tol) {
  std::map<std::size_t, double> out;
  for (const TrackSample& s : track) {
    const std::size_t k = match(truth, s.t_s, tol);
    if (k != npos) out[k] = (s.p_m - truth[k].p_lumen_m).norm() * kMilli;
  }
  return out;
}

double mean_in(const std::map<std::size_t, double>& err, std::size_t first, std::size_t last, std::size_t* count) {
  Accumulator a;
  for (auto it = err.lower_bound(first); it != err.end() && it->first <= last; ++it) a.add(it->second);
  if (count != nullptr) *count = a.n;
  return a.mean();
}

double rejection(double e_method, double e_magnetic) {
  if (!std::isfinite(e_method) || !std::isfinite(e_magnetic) || !(e_magnetic > 0.0)) return kNaN;
  return 1.0 - e_method / e_magnetic;
}

template <typename Flag>
Disturbance disturbance(const std::vector<TruthSample>& truth, const std::map<std::size_t, double>& err,
                        const std::map<std::size_t, double>* mag, Flag flag) {
  Disturbance d;
  Accumulator all;
  Accumulator all_mag;
  for (const auto& [first, last] : runs(truth, flag)) {
    Window w;
    w.start_s = truth[first].t_s;
    w.end_s = truth[last].t_s;
    w.mean_error_mm = mean_in(err, first, last, &w.samples);
    for (auto it = err.lower_bound(first); it != err.end() && it->first <= last; ++it) all.add(it->second);
    if (mag != nullptr) {
      w.magnetic_mean_error_mm = mean_in(*mag, first, last, nullptr);
      for (auto it = mag->lower_bound(first); it != mag->end() && it->first <= last; ++it) all_mag.add(it->second);
    }
    w.rejection = rejection(w.mean_error_mm, w.magnetic_mean_error_mm);
    d.windows.push_back(w);
  }
  if (!d.windows.empty()) {
    d.all.start_s = d.windows.front().start_s;
    d.all.end_s = d.windows.back().end_s;
  }
  d.all.samples = all.n;
  d.all.mean_error_mm = all.mean();
  d.all.magnetic_mean_error_mm = all_mag.mean();
  d.all.rejection = rejection(d.all.mean_error_mm, d.all.magnetic_mean_error_mm);
  return d;
}

// `what` names the reference in the message ("truth", "reference track").
template <typename Sample>
void check_times(const std::vector<Sample>& ref, const char* what) {
  if (ref.empty()) throw std::invalid_argument(fmt::format("evaluate: the {} has no samples", what));
  for (std::size_t i = 1; i < ref.size(); ++i) {
    if (!(ref[i].t_s > ref[i - 1].t_s)) {
      throw std::invalid_argument(
          fmt::format("evaluate: {} times not increasing at sample {} (t = {} s)", what, i, ref[i].t_s));
    }
  }
}

}  // namespace

double heading_error_deg(const Vec3& a, const Vec3& b) {
  const double na = a.norm();
  const double nb = b.norm();
  if (!(na > kMinNorm) || !(nb > kMinNorm) || !std::isfinite(na) || !std::isfinite(nb)) return kNaN;
  // atan2 rather than acos of the normalized dot product: acos loses half the digits near 0 deg, where
  // fixed-against-float differences live.
  return std::atan2(a.cross(b).norm(), a.dot(b)) * units::kRadToDeg;
}

TrackDifference compare_tracks(const std::vector<TrackSample>& reference, const std::vector<TrackSample>& track,
                               const EvalOptions& options) {
  check_times(reference, "reference track");
  const double tol = tolerance(reference, options);
  TrackDifference d;
  d.samples = track.size();
  Accumulator position;
  Accumulator heading;
  for (const TrackSample& s : track) {
    const std::size_t k = match(reference, s.t_s, tol);
    if (k == npos) continue;
    ++d.matched;
    position.add((s.p_m - reference[k].p_m).norm() * kMilli);
    const double a = heading_error_deg(s.heading, reference[k].heading);
    if (std::isfinite(a)) heading.add(a);
  }
  d.position = position.stats();
  d.heading = heading.angle_stats();
  return d;
}

std::string_view frame_name(TrackFrame f) { return f == TrackFrame::kLumen ? "lumen" : "belt"; }

TrackFrame default_frame(std::string_view method) {
  return method == "odometry-imu" ? TrackFrame::kLumen : TrackFrame::kBelt;
}

TrackReport evaluate_track(const std::vector<TruthSample>& truth, const std::vector<TrackSample>& track,
                           TrackFrame frame, const std::vector<TrackSample>* magnetic, const EvalOptions& options) {
  check_times(truth, "truth (truth.csv)");
  const double tol = tolerance(truth, options);
  TrackReport r;
  r.frame = frame;
  r.samples = track.size();
  Accumulator lumen;
  Accumulator body;
  Accumulator belt;
  Accumulator heading_sum;
  std::size_t first = npos;
  std::size_t last = npos;
  double last_error = kNaN;
  const TrackSample* first_row = nullptr;  // the track's first and previous matched rows
  const TrackSample* prev_row = nullptr;
  double path_m = 0.0;
  double excursion_m = 0.0;
  for (const TrackSample& s : track) {
    const std::size_t k = match(truth, s.t_s, tol);
    if (k == npos) continue;
    ++r.matched;
    if (first_row == nullptr) first_row = &s;
    if (prev_row != nullptr) path_m += (s.p_m - prev_row->p_m).norm();
    prev_row = &s;
    excursion_m = std::max(excursion_m, (s.p_m - first_row->p_m).norm());
    const TruthSample& t = truth[k];
    const double e = (s.p_m - t.p_lumen_m).norm() * kMilli;
    lumen.add(e);
    body.add((s.p_m - t.p_body_m).norm() * kMilli);
    if (frame == TrackFrame::kBelt) belt.add((s.p_m - t.p_belt_m).norm() * kMilli);
    const Vec3& ref = frame == TrackFrame::kBelt ? t.moment_belt_Am2 : t.heading_body;
    const double a = heading_error_deg(s.heading, ref);
    if (std::isfinite(a) && s.t_s - first_row->t_s >= options.heading_after_s) heading_sum.add(a);
    if (first == npos || k < first) first = k;
    if (last == npos || k >= last) {
      last = k;
      last_error = e;
    }
  }
  r.lumen = lumen.stats();
  r.body = body.stats();
  r.belt = belt.stats();
  r.heading = heading_sum.angle_stats();
  if (first != npos) {
    r.distance_travelled_mm = (truth[last].path_length_m - truth[first].path_length_m) * kMilli;
    r.final_error_mm = last_error;
    if (r.distance_travelled_mm > kMinDistance_mm) r.drift_percent = kPercent * last_error / r.distance_travelled_mm;
    r.net_distance_mm = (truth[last].p_lumen_m - truth[first].p_lumen_m).norm() * kMilli;
    if (r.net_distance_mm > kMinDistance_mm) r.distance_error_pct = kPercent * last_error / r.net_distance_mm;
    r.estimated_path_mm = path_m * kMilli;
    if (r.distance_travelled_mm > kMinDistance_mm) {
      r.path_scale_pct = kPercent * (r.estimated_path_mm / r.distance_travelled_mm - 1.0);
    }
    r.max_excursion_mm = excursion_m * kMilli;
  }
  const auto err = lumen_errors(truth, track, tol);
  std::map<std::size_t, double> mag;
  if (magnetic != nullptr) mag = lumen_errors(truth, *magnetic, tol);
  const auto* magp = magnetic != nullptr ? &mag : nullptr;
  r.gut = disturbance(truth, err, magp, [](const TruthSample& s) { return s.gut_moving; });
  r.belt_motion = disturbance(truth, err, magp, [](const TruthSample& s) { return s.belt_moving; });
  return r;
}

std::vector<fs::path> find_tracks(const fs::path& run_dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(run_dir, ec)) {
    if (entry.is_regular_file() && io::parse_track_file_name(entry.path().filename().string())) {
      out.push_back(entry.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

RunReport evaluate_run(const fs::path& run_dir, const std::vector<fs::path>& tracks, const EvalOptions& options) {
  RunReport rep;
  rep.run_dir = run_dir.string();
  const fs::path truth_file = run_dir / "truth.csv";
  if (!fs::exists(truth_file)) throw std::invalid_argument(fmt::format("{}: no truth.csv", run_dir.string()));
  io::ReadOptions ro;
  if (options.verify && fs::exists(run_dir / "meta.json")) io::check_run_files(run_dir, {"truth.csv"});
  const auto truth = io::read_truth_csv(truth_file, ro);
  if (truth.empty()) throw std::invalid_argument(fmt::format("{}: no truth samples (header only)", truth_file.string()));
  rep.truth_samples = truth.size();
  rep.scenario = io::read_run_meta(run_dir, ro).scenario;  // empty when there is no meta.json
  const std::vector<fs::path> files = tracks.empty() ? find_tracks(run_dir) : tracks;

  // Magnetic-only references by arithmetic: given tracks first, then the run directory.
  std::map<std::string, fs::path> magnetic;
  for (const auto& candidates : {files, find_tracks(run_dir)}) {
    for (const fs::path& f : candidates) {
      const auto name = io::parse_track_file_name(f.filename().string());
      if (name && name->method == "magnetic" && !magnetic.count(name->arith)) magnetic[name->arith] = f;
    }
  }
  std::map<fs::path, std::vector<TrackSample>> cache;
  const auto load = [&](const fs::path& f) -> const std::vector<TrackSample>& {
    auto it = cache.find(f);
    if (it == cache.end()) it = cache.emplace(f, io::read_track_csv(f, ro)).first;
    return it->second;
  };
  for (const fs::path& f : files) {
    const auto name = io::parse_track_file_name(f.filename().string());
    const std::string method = name ? name->method : std::string();
    const std::string arith = name ? name->arith : std::string();
    const TrackFrame frame = options.frame.value_or(default_frame(method));
    const fs::path* ref = nullptr;
    if (auto it = magnetic.find(arith); it != magnetic.end()) {
      ref = &it->second;
    } else if (auto fl = magnetic.find("float"); fl != magnetic.end()) {
      ref = &fl->second;
    }
    const auto& track = load(f);
    if (track.empty()) throw std::invalid_argument(fmt::format("{}: no track samples (header only)", f.string()));
    TrackReport r = evaluate_track(truth, track, frame, ref != nullptr ? &load(*ref) : nullptr, options);
    if (r.matched == 0) {
      throw std::invalid_argument(fmt::format("{}: none of its {} rows matches a truth sample in time (a track of "
                                              "another run, or a wrong --tolerance?)", f.string(), track.size()));
    }
    r.file = f.string();
    r.method = method;
    r.arith = arith;
    if (ref != nullptr) r.magnetic_reference = ref->string();
    rep.tracks.push_back(std::move(r));
  }
  return rep;
}

double student_t95(std::size_t dof) {
  // t(0.975, dof) for dof = 1 … 30 (standard tables, 3 decimals).
  static constexpr double kTable[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  constexpr std::size_t kTableSize = sizeof kTable / sizeof kTable[0];
  if (dof == 0) return kNaN;
  if (dof <= kTableSize) return kTable[dof - 1];
  constexpr double z = 1.959964;  // normal 97.5 % quantile
  const double v = static_cast<double>(dof);
  const double z3 = z * z * z;
  const double z5 = z3 * z * z;
  return z + (z3 + z) / (4.0 * v) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * v * v);
}

SeedSummary summarize_seeds(const std::vector<double>& values) {
  SeedSummary s;
  double sum = 0.0;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++s.n;
  }
  if (s.n == 0) return s;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double ss = 0.0;
  for (const double v : values) {
    if (std::isfinite(v)) ss += (v - s.mean) * (v - s.mean);
  }
  const double sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  s.ci95 = student_t95(s.n - 1) * sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

}  // namespace wf::golden::eval
