// Fixed vs float on the same inputs; the markdown report.
#include "host/chip_driver/precision.hpp"

#include "host/chip_driver/chip_driver.hpp"

#include "golden/algorithms/method1/calibration.hpp"
#include "golden/algorithms/fusion/register.hpp"
#include "golden/algorithms/magnetic/tracker.hpp"
#include "golden/algorithms/method1/method1.hpp"
#include "golden/experiments/eval/evaluate.hpp"
#include "model/formats/cast.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <sstream>

namespace wf::host {

using namespace wf::golden;  // this file converts golden run data for the chip

namespace {

constexpr std::size_t kTruthFixEvery = 5;  // OPT_AVG_SAMPLE_NUM: one host fix per 5 belt samples

// The numbers come from golden/experiments/eval (compare_tracks): one matching rule, one set of
// statistics and one heading-error formula for every report. Both tracks are stamped at the same
// sample times, so the time match pairs row i with row i.
MethodPrecision compare(const std::string& method, const std::vector<TrackSample>& flt, const FixedRun& fx) {
  MethodPrecision m;
  m.method = method;
  for (const auto& r : fx.trace.records) m.status |= static_cast<std::uint32_t>(r.out.status);
  if (flt.empty()) return m;  // nothing to compare: zero rows, zero error
  const golden::eval::TrackDifference d = golden::eval::compare_tracks(flt, fx.track);
  m.rows = d.matched;
  if (d.position.n > 0) {
    m.pos_mean_mm = d.position.mean_mm;
    m.pos_max_mm = d.position.max_mm;
  }
  if (d.heading.n > 0) {
    m.heading_mean_deg = d.heading.mean_deg;
    m.heading_max_deg = d.heading.max_deg;
  }
  return m;
}

/// Min/max raw of one quantity, merged over every record and every method of a scenario.
void add_range(std::vector<RangeUse>& ranges, const std::string& quantity, const model::FormatInfo& f,
               std::int64_t lo, std::int64_t hi) {
  auto it = std::find_if(ranges.begin(), ranges.end(), [&](const RangeUse& u) { return u.quantity == quantity; });
  if (it == ranges.end()) {
    ranges.push_back({quantity, f.name, lo, hi, 0.0, model::to_real(f.max_raw(), f), 0});
    it = ranges.end() - 1;
  }
  it->min_raw = std::min(it->min_raw, lo);
  it->max_raw = std::max(it->max_raw, hi);
  const std::int64_t peak = std::max(std::abs(it->min_raw), std::abs(it->max_raw));
  it->used = model::to_real(peak, f);
  it->headroom_bits = peak > 0 ? static_cast<int>(std::floor(std::log2(static_cast<double>(f.max_raw()) / static_cast<double>(peak))))
                               : f.w - 1;
}

/// Range of every accumulator and state of the chip over a run: the record's outputs (attitude,
/// heading, D_mx, distance, position, alpha) and the calibrated IMU values the AHRS integrates.
void track_ranges(const FixedRun& fx, std::vector<RangeUse>& ranges) {
  namespace f = model::fmts;
  struct MinMax {
    std::int64_t lo = std::numeric_limits<std::int64_t>::max(), hi = std::numeric_limits<std::int64_t>::min();
    void add(std::int64_t v) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  MinMax quat, heading, dmx, dist, pos, alpha, imu_cal, mag_cal;
  const model::CalibSettings cal_s = model::CalibSettings::from([&] {
    model::RegisterFile r;
    for (int k = 0; k < model::kRegCount; ++k) r.write(static_cast<model::Reg>(k), fx.trace.regs[static_cast<std::size_t>(k)]);
    return r;
  }());
  for (const auto& r : fx.trace.records) {
    for (const auto v : r.out.quat) quat.add(v);
    for (const auto v : r.out.heading) heading.add(v);
    dmx.add(r.out.d_mx);
    dist.add(r.out.dist);
    for (const auto v : r.out.pos) pos.add(v);
    alpha.add(r.out.alpha);
    std::uint32_t st = 0;
    const model::CalibOut c = model::CalibBlock::step(r.in.accel, r.in.gyro, r.in.mag, cal_s, st);
    for (int i = 0; i < 3; ++i) {
      imu_cal.add(c.acc[static_cast<std::size_t>(i)]);
      imu_cal.add(c.gyro[static_cast<std::size_t>(i)]);
      mag_cal.add(c.mag[static_cast<std::size_t>(i)]);
    }
  }
  if (fx.trace.records.empty()) return;
  add_range(ranges, "calibrated accel / gyro (LSB)", f::ImuCal::info, imu_cal.lo, imu_cal.hi);
  add_range(ranges, "calibrated magnetometer (LSB)", f::MagCal::info, mag_cal.lo, mag_cal.hi);
  add_range(ranges, "quaternion component", f::Quat::info, quat.lo, quat.hi);
  add_range(ranges, "heading component", f::Heading::info, heading.lo, heading.hi);
  add_range(ranges, "D_mx per sample (m)", f::Dmx::info, dmx.lo, dmx.hi);
  add_range(ranges, "total distance (m)", f::Dist::info, dist.lo, dist.hi);
  add_range(ranges, "position component (m)", f::Pos::info, pos.lo, pos.hi);
  add_range(ranges, "alpha", f::Alpha::info, alpha.lo, alpha.hi);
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

}  // namespace

std::string status_names(std::uint32_t st) {
  std::string s;
  for (const model::BitInfo& b : model::kBits) {
    if (b.sticky && (st >> b.bit) & 1u) s += (s.empty() ? "" : " ") + std::string(b.name);
  }
  return s.empty() ? "none" : s;
}

bool meets_goals(const MethodPrecision& m) {
  return m.pos_mean_mm <= kGoalMeanMm && m.pos_max_mm <= kGoalMaxMm && m.heading_max_deg <= kGoalHeadingDeg &&
         m.status == 0;
}

ScenarioPrecision measure_precision(const RunData& run_in, const Config& config, bool has_magnet,
                                    std::size_t max_solver_samples, const std::vector<std::string>& methods) {
  const auto wanted = [&](ChipMethod m) {
    return methods.empty() || std::find(methods.begin(), methods.end(), method_name(m)) != methods.end();
  };
  ScenarioPrecision out;
  out.scenario = run_in.scenario_name;
  out.samples = run_in.capsule.size();
  // Same inputs: the chip sees every capsule sample, so the float model is given every one too, and
  // it runs on the calibration exactly as the chip's registers hold it.
  RunData run = run_in;
  for (auto& c : run.capsule) c.delivered = true;
  if (wanted(ChipMethod::kOdometryImu)) {
    const method1::ImuCalibration host = method1::host_calibration(run, config);
    model::Datapath chip;
    configure_chip(chip, config, run.imu_scale, host, ChipMethod::kOdometryImu);
    const method1::ImuCalibration cal = programmed_calibration(chip, run.imu_scale, config.capsule.sample_period_s, host);
    const auto flt = method1::to_track(method1::run_method1(run, config, method1::AhrsKind::kHardware, cal));
    const FixedRun fx = run_fixed_method1(run, config, cal);
    out.methods.push_back(compare("odometry-imu", flt, fx));
    track_ranges(fx, out.ranges);
  }
  if (has_magnet && (wanted(ChipMethod::kOdometryMag) || wanted(ChipMethod::kMagnetOFuse))) {
    const fusion::Method2Settings s = method2_settings_from(config);
    const std::vector<BeltSample> belt = method1::calibrated_belt(run.belt, config.calibration);
    std::vector<fusion::MagFix> mf;
    std::vector<std::size_t> at;
    const bool solver = belt.size() <= max_solver_samples;
    if (solver) {
      fusion::fixes_for_fusion(magnetic::localize_magnetic(belt, s.magnetic, nullptr), &mf, &at);
    } else {
      truth_fixes(run, &mf, &at);
    }
    for (const ChipMethod m : {ChipMethod::kOdometryMag, ChipMethod::kMagnetOFuse}) {
      if (!wanted(m)) continue;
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
     << "Generated by `" << command << "` (do not edit by hand; regenerate after any change of a format,\n"
     << "a datapath block or a scenario). Every scenario of `golden/scenarios/` is simulated, then each chip\n"
     << "method runs in float (golden) and in fixed point (model/datapath) on the same inputs: every capsule\n"
     << "sample; for Method 1 the host calibration exactly as the chip's registers hold it (docs/model.md,\n"
     << "\"Host and chip\"); for Method 2 the same host fixes, from the float magnetic solver, or from the\n"
     << "truth every 5th sample where the solver would take too long. The error is what the fixed-point\n"
     << "arithmetic adds. Formats and their reasons: [model.md](model.md).\n\n"
     << "Goals: mean added position error <= " << kGoalMeanMm << " mm, max <= " << kGoalMaxMm
     << " mm, heading <= " << kGoalHeadingDeg << " deg; no sticky status bit.\n\n"
     << "| scenario | samples | method | fixes | rows | mean mm | max mm | heading mean deg | heading max deg | sticky status | goals |\n"
     << "|---|---:|---|---|---:|---:|---:|---:|---:|---|---|\n";
  bool all_ok = true;
  for (const auto& r : results) {
    for (const auto& m : r.methods) {
      const bool ok = meets_goals(m);
      all_ok = all_ok && ok;
      os << "| " << r.scenario << " | " << r.samples << " | " << m.method << " | " << (m.fixes.empty() ? "-" : m.fixes)
         << " | " << m.rows << " | " << fmt(m.pos_mean_mm, 6) << " | " << fmt(m.pos_max_mm, 6) << " | "
         << fmt(m.heading_mean_deg, 6) << " | " << fmt(m.heading_max_deg, 6) << " | " << status_names(m.status)
         << " | " << (ok ? "met" : "**missed**") << " |\n";
    }
  }
  os << "\nAll goals " << (all_ok ? "met" : "**not all met**") << ". A sticky status bit (an overflow, a\n"
     << "clamped register, a zero vector met in a normalization, a gyro restart) counts as a missed goal.\n\n";
  // The ranges of the longest run (the 8-hour exam in the full report): where an accumulator would
  // overflow first.
  const auto longest = std::max_element(results.begin(), results.end(),
                                        [](const auto& a, const auto& b) { return a.samples < b.samples; });
  if (longest != results.end()) {
    os << "## Accumulator and state ranges: " << longest->scenario << "\n\n"
       << "Smallest and largest raw value each accumulator and state reached over the " << longest->samples
       << " samples of `" << longest->scenario << "`, every method,\nand the integer bits its format never used "
       << "(headroom: the value could grow 2^headroom times before saturating).\n\n"
       << "| quantity | format | min raw | max raw | largest abs value | capacity | headroom bits |\n"
       << "|---|---|---:|---:|---:|---:|---:|\n";
    for (const auto& u : longest->ranges) {
      os << "| " << u.quantity << " | " << u.format << " | " << u.min_raw << " | " << u.max_raw << " | "
         << fmt(u.used, 6) << " | " << fmt(u.capacity, 6) << " | " << u.headroom_bits << " |\n";
    }
  }
  return os.str();
}

}  // namespace wf::host
