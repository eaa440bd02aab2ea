// Fixed vs float on the same inputs; the markdown report.
#include "golden/fixed_adapter/precision.hpp"

#include "golden/fixed_adapter/fixed_adapter.hpp"
#include "golden/algorithms/fusion/register.hpp"
#include "golden/algorithms/magnetic/tracker.hpp"
#include "golden/algorithms/method1/method1.hpp"
#include "model/formats/cast.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace wf::golden::fixed {

namespace {

constexpr double kMmPerM = 1000.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr std::size_t kTruthFixEvery = 5;  // OPT_AVG_SAMPLE_NUM: one host fix per 5 belt samples
/// Goals of issue 6.
constexpr double kGoalMeanMm = 0.05, kGoalMaxMm = 0.2, kGoalHeadingDeg = 0.05;

MethodPrecision compare(const std::string& method, const std::vector<TrackSample>& flt, const FixedRun& fx) {
  MethodPrecision m;
  m.method = method;
  m.rows = std::min(flt.size(), fx.track.size());
  double sum_p = 0.0, sum_h = 0.0;
  for (std::size_t i = 0; i < m.rows; ++i) {
    const double dp = (fx.track[i].p_m - flt[i].p_m).norm() * kMmPerM;
    const Vec3 a = fx.track[i].heading.normalized(), b = flt[i].heading.normalized();
    const double dh = std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
    sum_p += dp;
    sum_h += dh;
    m.pos_max_mm = std::max(m.pos_max_mm, dp);
    m.heading_max_deg = std::max(m.heading_max_deg, dh);
  }
  if (m.rows > 0) {
    m.pos_mean_mm = sum_p / static_cast<double>(m.rows);
    m.heading_mean_deg = sum_h / static_cast<double>(m.rows);
  }
  for (const auto& r : fx.trace.records) m.status |= static_cast<std::uint32_t>(r.out.status);
  return m;
}

void track_ranges(const FixedRun& fx, std::vector<RangeUse>& ranges) {
  using model::fmts::Dist;
  using model::fmts::Dmx;
  using model::fmts::Pos;
  double dmx = 0.0, dist = 0.0, pos = 0.0;
  for (const auto& r : fx.trace.records) {
    dmx = std::max(dmx, std::fabs(model::to_real(r.out.d_mx, Dmx::info)));
    dist = std::max(dist, std::fabs(model::to_real(r.out.dist, Dist::info)));
    for (const auto p : r.out.pos) pos = std::max(pos, std::fabs(model::to_real(p, Pos::info)));
  }
  const auto add = [&](const char* q, const model::FormatInfo& f, double used) {
    for (auto& u : ranges) {
      if (u.quantity == q) {
        u.used = std::max(u.used, used);
        return;
      }
    }
    ranges.push_back({q, f.name, used, model::to_real(f.max_raw(), f)});
  };
  add("D_mx per sample (m)", Dmx::info, dmx);
  add("total distance (m)", Dist::info, dist);
  add("position component (m)", Pos::info, pos);
}

void truth_fixes(const RunData& run, std::vector<fusion::MagFix>* fixes, std::vector<std::size_t>* at) {
  for (std::size_t k = 0; k < run.truth.size() && k < run.belt.size(); k += kTruthFixEvery) {
    const TruthSample& t = run.truth[k];
    const Vec3 h = t.moment_belt_Am2.norm() > 0.0 ? t.moment_belt_Am2.normalized() : Vec3::UnitX();
    fixes->push_back({t.t_s, t.p_belt_m, h});
    at->push_back(k);
  }
}

std::string fmt(double v, int digits) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << v;
  return os.str();
}

std::string status_names(std::uint32_t st) {
  std::string s;
  for (const model::BitInfo& b : model::kBits) {
    if (b.sticky && (st >> b.bit) & 1u) s += (s.empty() ? "" : " ") + std::string(b.name);
  }
  return s.empty() ? "none" : s;
}

}  // namespace

ScenarioPrecision measure_precision(const RunData& run_in, const Config& config, bool has_magnet,
                                    std::size_t max_solver_samples) {
  ScenarioPrecision out;
  out.scenario = run_in.scenario_name;
  out.samples = run_in.capsule.size();
  // Same inputs: the chip sees every capsule sample, so the float model is given every one too.
  RunData run = run_in;
  for (auto& c : run.capsule) c.delivered = true;
  {
    const auto flt = method1::to_track(method1::run_method1(run, config, method1::AhrsKind::hardware));
    const FixedRun fx = run_fixed_method1(run, config);
    out.methods.push_back(compare("odometry-imu", flt, fx));
    track_ranges(fx, out.ranges);
  }
  if (has_magnet) {
    const fusion::Method2Settings s = method2_settings_from(config);
    const std::vector<BeltSample> belt = equalized_belt(run.belt, config.calibration);
    std::vector<fusion::MagFix> mf;
    std::vector<std::size_t> at;
    const bool solver = belt.size() <= max_solver_samples;
    if (solver) {
      fusion::fixes_for_fusion(magnetic::localize_magnetic(belt, s.magnetic, nullptr), &mf, &at);
    } else {
      truth_fixes(run, &mf, &at);
    }
    for (const ChipMethod m : {ChipMethod::kOdometryMag, ChipMethod::kMagnetOFuse}) {
      const auto kind = m == ChipMethod::kMagnetOFuse ? fusion::TrackKind::kMagnetOFuse : fusion::TrackKind::kOdometryMag;
      const auto flt = fusion::fuse_track(belt, mf, at, s.fusion, kind);
      const FixedRun fx = run_fixed_method2(belt, mf, at, config, run.imu_scale, m);
      MethodPrecision p = compare(method_name(m), flt, fx);
      p.fixes = solver ? "solver" : "truth";
      out.methods.push_back(p);
      track_ranges(fx, out.ranges);
    }
  }
  return out;
}

std::string precision_markdown(const std::vector<ScenarioPrecision>& results, const std::string& command) {
  std::ostringstream os;
  os << "# Precision of the fixed-point chip model\n\n"
     << "Generated by `" << command << "` (do not edit by hand). Every scenario of `golden/scenarios/` is\n"
     << "simulated, then each chip method runs in float (golden) and in fixed point (model/datapath) on the\n"
     << "same inputs: every capsule sample, and for Method 2 the same host fixes (from the float magnetic\n"
     << "solver, or from the truth every 5th sample where the solver would take too long). The error is\n"
     << "what the fixed-point arithmetic adds. Formats and their reasons: [model.md](model.md).\n\n"
     << "Goals (issue 6): mean added position error <= " << kGoalMeanMm << " mm, max <= " << kGoalMaxMm
     << " mm, heading <= " << kGoalHeadingDeg << " deg; no overflow flag.\n\n"
     << "| scenario | samples | method | fixes | rows | mean mm | max mm | heading mean deg | heading max deg | sticky status | goals |\n"
     << "|---|---:|---|---|---:|---:|---:|---:|---:|---|---|\n";
  bool all_ok = true;
  for (const auto& r : results) {
    for (const auto& m : r.methods) {
      const bool ok = m.pos_mean_mm <= kGoalMeanMm && m.pos_max_mm <= kGoalMaxMm &&
                      m.heading_max_deg <= kGoalHeadingDeg &&
                      (m.status & ~(model::sticky::ZeroNorm | model::sticky::GyroRestart)) == 0;
      all_ok = all_ok && ok;
      os << "| " << r.scenario << " | " << r.samples << " | " << m.method << " | " << (m.fixes.empty() ? "-" : m.fixes)
         << " | " << m.rows << " | " << fmt(m.pos_mean_mm, 6) << " | " << fmt(m.pos_max_mm, 6) << " | "
         << fmt(m.heading_mean_deg, 6) << " | " << fmt(m.heading_max_deg, 6) << " | " << status_names(m.status)
         << " | " << (ok ? "met" : "**missed**") << " |\n";
    }
  }
  os << "\nAll goals " << (all_ok ? "met" : "**not all met**") << ". `ZeroNorm` and `GyroRestart` are events of the\n"
     << "inputs (a zero vector reached a normalization; the gyro exceeded its range), not overflows.\n\n"
     << "## Accumulator ranges\n\n"
     << "Largest magnitude each accumulator reached, against its format's capacity.\n\n"
     << "| scenario | quantity | format | used | capacity | margin |\n|---|---|---|---:|---:|---:|\n";
  for (const auto& r : results) {
    for (const auto& u : r.ranges) {
      os << "| " << r.scenario << " | " << u.quantity << " | " << u.format << " | " << fmt(u.used, 6) << " | "
         << fmt(u.capacity, 6) << " | " << (u.used > 0.0 ? fmt(u.capacity / u.used, 1) + "x" : "-") << " |\n";
    }
  }
  return os.str();
}

}  // namespace wf::golden::fixed
