// Coordinate-wise grid search of the testbed's error parameters on the fit set (docs/results.md, "Fit set").
#include "golden/experiments/bench/testbed_fit.hpp"

#include "golden/testbed/toml_reader.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace wf::golden::fusion {

namespace {

constexpr double kGoalFraction = 0.15;  // the fit's goal (docs/results.md): within 15 % of the thesis, or its sd if larger

std::vector<double> steps(double lo, double hi, double step) {
  std::vector<double> out;
  for (double v = lo; v <= hi + step * 1e-6; v += step) out.push_back(std::round(v / step) * step);
  return out;
}

// `table` ("sensors.belt") of `root`, created when missing.
toml::table& subtable(toml::table& root, const std::string& dotted) {
  toml::table* t = &root;
  std::size_t start = 0;
  while (start <= dotted.size()) {
    const std::size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!t->contains(part)) t->insert(part, toml::table{});
    t = (*t)[part].as_table();
    if (t == nullptr) throw std::runtime_error("bench fit: overlay key " + dotted + " is not a table");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return *t;
}

// Writes `t` as TOML, one [dotted.table] per table of plain keys, numbers with %.10g (toml++'s own
// formatter writes 17 digits, 0.0005 as 0.00050000000000000001).
void write_table(std::ostringstream& s, const toml::table& t, const std::string& name) {
  bool header = false;
  for (const auto& [k, v] : t) {
    if (v.is_table()) continue;
    if (!header && !name.empty()) s << (s.tellp() > 0 ? "\n" : "") << '[' << name << "]\n";
    header = true;
    s << k.str() << " = ";
    if (const auto d = v.value_exact<double>()) {
      char b[64];
      std::snprintf(b, sizeof b, "%.10g", *d);
      std::string txt = b;
      if (txt.find_first_of(".eEn") == std::string::npos) txt += ".0";  // stays a TOML float
      s << txt;
    } else if (const auto i = v.value_exact<std::int64_t>()) {
      s << *i;
    } else if (const auto b = v.value_exact<bool>()) {
      s << (*b ? "true" : "false");
    } else if (const auto str = v.value_exact<std::string>()) {
      s << toml::value<std::string>(*str);
    } else {
      throw std::runtime_error("bench fit: overlay key " + name + "." + std::string(k.str()) +
                               ": only numbers, booleans and strings are supported");
    }
    s << '\n';
  }
  for (const auto& [k, v] : t) {
    if (const toml::table* sub = v.as_table()) write_table(s, *sub, name.empty() ? std::string(k.str()) : name + "." + std::string(k.str()));
  }
}

std::string to_text(const toml::table& t) {
  std::ostringstream s;
  write_table(s, t, "");
  return s.str();
}

}  // namespace

std::vector<FitParameter> default_fit_parameters() {
  const std::vector<std::string> lines = {"line_150mm", "line_600mm"};
  const std::vector<std::string> tracks = {"tracks_3d_1", "tracks_3d_2", "tracks_3d_3", "tracks_3d_4"};
  const std::vector<std::string> magnetic = {"stationary_60s", "speed_5mm_s", "speed_70mm_s"};
  std::vector<std::string> cameras = lines;  // the cameras' slip acts on both capsules' odometry
  cameras.insert(cameras.end(), tracks.begin(), tracks.end());
  std::vector<std::string> field = magnetic;  // the power-line field reaches the IMU magnetometer too
  field.insert(field.end(), lines.begin(), lines.end());
  // Grids stay inside what each mechanism can physically be (docs/testbed.md, "Error mechanisms").
  return {
      // Method 1 lines (Fig 4.4): the slip on mucus and its growth as the window fouls.
      {"sensors.camera", "slip_mean", steps(0.0, 0.05, 0.005), cameras, {kMethod1Column, "odometry-mag"}},
      {"sensors.camera", "slip_growth_per_m", steps(0.0, 0.1, 0.01), cameras, {kMethod1Column, "odometry-mag"}},
      // Odometry on the tracks (Fig 6.6): MagnetOFuse steps along the magnet's moment, so the magnet's
      // tilt in the capsule turns every step.
      {"capsule", "magnet_tilt_rms_deg", steps(0.0, 8.0, 0.5), tracks, {"odometry-mag"}},
      // Magnetic at rest and at 0.5 / 7 cm/s (Fig 6.4, Table 6.1): power-line field, the belt sensors'
      // placement error left after the offset equalizer, their gain and axis errors, and the delay to the
      // host's time stamp.
      {"sensors.ambient", "mains_rms_uT", steps(0.0, 20.0, 2.5), field, {"magnetic", kMethod1Column}},
      // The arm's hold error (Fig 6.4's jitter at rest): the capsule wanders about its programmed position.
      {"capsule", "holder_jitter_rms_m", steps(0.0, 0.002, 0.00025), magnetic, {"magnetic"}},
      // The arm's backlash: the capsule lags its programmed position while it moves (Table 6.1), not at rest.
      {"capsule", "holder_backlash_m", steps(0.0, 0.004, 0.0005), magnetic, {"magnetic"}},
      // The arm's drag lag: the surface's drag tilts the capsule in the grabber while it slides, up to the
      // grabber's clearance, so the lag saturates with speed (Table 6.1 is flat from 3 cm/s); zero at rest.
      // The saturation speed's grid spans the thesis's speeds geometrically (it starts at the middle one).
      {"capsule", "holder_drag_max_m", steps(0.0, 0.004, 0.0005), magnetic, {"magnetic"}},
      {"capsule", "holder_drag_speed_mps", {0.0025, 0.005, 0.01, 0.02, 0.04}, magnetic, {"magnetic"}},
      {"sensors.belt", "position_error_m", steps(0.0, 0.004, 0.0005), magnetic, {"magnetic"}},
      {"sensors.belt", "gain_error", steps(0.0, 0.05, 0.005), magnetic, {"magnetic"}},
      {"sensors.belt", "misalignment_deg", steps(0.0, 3.0, 0.5), magnetic, {"magnetic"}},
      {"sensors.belt", "transfer_latency_s", steps(0.0, 0.04, 0.005), magnetic, {"magnetic"}},
  };
}

double fit_tolerance(const ResultRow& row) {
  double sd = 0.0;
  if (row.experiment == "stationary_60s" && row.method == "magnetic" && row.metric == "error_mean_mm") {
    sd = thesis_reference(row.experiment, row.method, "error_sd_mm").thesis;
  }
  return std::max(sd, kGoalFraction * std::abs(row.thesis));
}

double fit_loss(const std::vector<ResultRow>& rows) {
  double j = 0.0;
  for (const auto& r : rows) {
    if (r.role != Role::kFit || !std::isfinite(r.thesis)) continue;
    const double m = r.summary.mean;
    if (!std::isfinite(m)) return std::numeric_limits<double>::infinity();
    const double z = (m - r.thesis) / fit_tolerance(r);
    j += z * z;
  }
  return j;
}

FitResult fit_testbed(const FitOptions& o) {
  toml::table overlay = parse_toml(o.priors_text, o.priors_source);
  FitResult res;
  // Start every parameter at its prior (or 0 when the priors do not set it).
  std::vector<double> value(o.parameters.size(), 0.0);
  for (std::size_t i = 0; i < o.parameters.size(); ++i) {
    const FitParameter& p = o.parameters[i];
    toml::table& t = subtable(overlay, p.table);
    if (const auto v = t[p.key].value<double>()) value[i] = *v;
    t.insert_or_assign(p.key, value[i]);
  }
  std::size_t total = 0;
  for (const auto& p : o.parameters) total += p.grid.size();
  total *= static_cast<std::size_t>(o.passes);
  std::size_t done = 0;
  const auto evaluate = [&](const FitParameter* p) {
    BenchOptions b = o.bench;
    b.out_dir.clear();
    b.fit_set_only = true;
    b.overlay_text = to_text(overlay);
    b.overlay_source = o.priors_source + " (fit candidate)";
    b.progress = nullptr;
    if (p != nullptr) {
      b.only_scenarios = p->scenarios;
      b.only_methods = p->methods;
    }
    ++res.evaluations;
    return run_thesis_bench(b);
  };
  for (int pass = 0; pass < o.passes; ++pass) {
    for (std::size_t i = 0; i < o.parameters.size(); ++i) {
      const FitParameter& p = o.parameters[i];
      toml::table& t = subtable(overlay, p.table);
      double best = value[i];
      double best_loss = std::numeric_limits<double>::infinity();
      for (const double v : p.grid) {
        if (o.progress) {
          char what[128];
          std::snprintf(what, sizeof what, "pass %d %s=%g", pass + 1, p.key.c_str(), v);
          o.progress(static_cast<double>(done) / static_cast<double>(total), what);
        }
        ++done;
        t.insert_or_assign(p.key, v);
        const double j = fit_loss(evaluate(&p).rows);
        if (j < best_loss) {  // ties keep the smaller value: the grid is ascending
          best_loss = j;
          best = v;
        }
      }
      value[i] = best;
      t.insert_or_assign(p.key, best);
    }
  }
  res.fit_rows = evaluate(nullptr);
  res.loss = fit_loss(res.fit_rows.rows);
  for (std::size_t i = 0; i < o.parameters.size(); ++i)
    res.fitted.emplace_back(o.parameters[i].table + "." + o.parameters[i].key, value[i]);
  std::ostringstream head;
  head << "# The testbed's error parameters: written by `wcefuse bench fit` (golden/experiments/bench/testbed_fit.cpp);\n"
          "# do not edit by hand. The physical priors come from "
       << o.priors_source << " (argued in docs/testbed.md,\n# \"Error mechanisms\"); the fitted keys are:\n";
  for (const auto& [k, v] : res.fitted) head << "#   " << k << " = " << v << '\n';
  head << "# found by a coordinate-wise grid search (" << o.passes << " passes, " << res.evaluations
       << " evaluations, " << o.bench.seeds << " seeds each) minimizing sum((ours - thesis) / tolerance)^2 over the fit set:\n";
  for (const auto& r : res.fit_rows.rows) {
    if (r.role != Role::kFit) continue;
    char line[256];
    std::snprintf(line, sizeof line, "#   %-16s %-13s %-19s thesis %6.2f  ours %6.2f  (tolerance %.2f)\n",
                  r.experiment.c_str(), r.method.c_str(), r.metric.c_str(), r.thesis, r.summary.mean, fit_tolerance(r));
    head << line;
  }
  char loss[64];
  std::snprintf(loss, sizeof loss, "# loss %.3f\n\n", res.loss);
  head << loss;
  res.overlay_toml = head.str() + to_text(overlay);
  if (o.progress) o.progress(1.0, "done");
  return res;
}

}  // namespace wf::golden::fusion
