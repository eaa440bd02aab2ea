#include "golden/algorithms/magnetic/tracker.hpp"

#include "golden/algorithms/magnetic/lm.hpp"
#include "golden/algorithms/magnetic/problem.hpp"
#include "golden/algorithms/magnetic/pso.hpp"

#include "golden/common/records/units.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace wf::golden::magnetic {

namespace {
constexpr double kTimeEpsilon_s = 1e-9;    // sample times are multiples of the period: absorb rounding
constexpr double kBoundsSlack_m = 1e-6;    // a fix this close to OPT_BOUNDS still counts as inside
constexpr std::uint64_t kSeedStride = 0x9E3779B97F4A7C15ULL;  // decorrelates successive PSO seeds
constexpr int kMaxOutOfBoundsWarnings = 5;  // dropped fixes named one by one; the rest only counted

// The settings after their validation table (settings.hpp check_settings); throws std::invalid_argument.
MagneticSettings checked(MagneticSettings s) {
  check_settings(s);
  return s;
}
}  // namespace

MagneticTracker::MagneticTracker(MagneticSettings settings)
    : s_(checked(std::move(settings))),
      health_(static_cast<int>(s_.belt.sensor_positions_m.size()), s_.belt.full_scale_T, s_.health),
      bt_known_(dipole_constant_Tm3(s_.magnet.moment_Am2)) {}

std::vector<std::string> MagneticTracker::take_warnings() { return std::exchange(warnings_, {}); }

bool MagneticTracker::inside_bounds(const Vec3& p_m) const {
  if (!p_m.allFinite()) return false;
  for (int d = 0; d < 3; ++d) {
    const auto k = static_cast<std::size_t>(d);
    if (p_m(d) < s_.pso.lower[k] - kBoundsSlack_m || p_m(d) > s_.pso.upper[k] + kBoundsSlack_m) return false;
  }
  return true;
}

bool MagneticTracker::acceptable(const MagneticFix& fix, bool check_jump) const {
  if (!fix.pose.p_m.allFinite() || !fix.pose.h.allFinite()) return false;
  if (fix.relative_residual > s_.lm.max_relative_residual) return false;
  if (!inside_bounds(fix.pose.p_m)) return false;
  if (check_jump && last_ && (fix.pose.p_m - last_->pose.p_m).norm() > s_.lm.max_jump_m) return false;
  return true;
}

MagneticFix MagneticTracker::solve(const std::vector<Vec3>& mean_T, const std::vector<bool>& usable, double t_s,
                                   std::size_t index) {
  const Problem problem(s_.belt.sensor_positions_m, mean_T, usable, s_.pairs);
  const bool estimate = s_.magnet.estimate_strength;
  auto finish = [&](const LmResult& lm, FixSource src) {
    MagneticFix f;
    f.t_s = t_s;
    f.last_sample = index;
    f.pose = lm.pose;
    f.source = src;
    f.lm_iterations = lm.iterations;
    f.active_sensors = problem.active_count();
    const double m = problem.measurement_cost();
    f.relative_residual = m > 0.0 ? std::sqrt(lm.cost_T2 / m) : 0.0;
    return f;
  };
  auto global = [&](FixSource src) {
    const std::uint64_t seed = s_.seed + kSeedStride * pso_count_++;
    PsoResult pso = run_pso(problem, s_.pso, estimate || s_.pso.profile_strength, bt_known_, seed);
    if (!estimate) pso.pose.bt_Tm3 = bt_known_;
    const LmResult lm = run_lm(problem, pso.pose, s_.lm, estimate);
    MagneticFix f = finish(lm, src);
    f.suspect = !acceptable(f, false);
    lm_since_pso_ = 0;
    // A global search that cannot satisfy the checks either means the data, not the start, is the
    // problem (magnet outside the box, strong interference): until the next scheduled PSO, LM fixes
    // are kept (flagged) instead of repeating a futile PSO every 100 ms.
    no_fallback_ = f.suspect;
    return f;
  };
  if (!last_ || lm_since_pso_ >= s_.policy.max_opt_cycle) {
    ++stats_.pso_runs;
    return global(FixSource::kPso);
  }
  MagnetPose start = last_->pose;
  if (!estimate) start.bt_Tm3 = bt_known_;
  const LmResult lm = run_lm(problem, start, s_.lm, estimate);
  MagneticFix f = finish(lm, FixSource::kLm);
  const bool ok = lm.status == LmStatus::kConverged && acceptable(f, true);
  if (ok || no_fallback_) {
    f.suspect = !ok;
    ++lm_since_pso_;
    ++stats_.lm_fixes;
    stats_.suspect += f.suspect ? 1 : 0;
    return f;
  }
  ++stats_.lm_failures;
  return global(FixSource::kPsoFallback);
}

std::optional<MagneticFix> MagneticTracker::push(const BeltSample& sample, std::size_t index) {
  check_finite(sample, index);
  // Readings beyond the settings' belt have no position: they would be ignored without a word. (Fewer
  // readings are sensors without a value: "missing", health.hpp.)
  if (sample.b_T.size() > s_.belt.sensor_positions_m.size()) {
    throw std::invalid_argument("belt sample " + std::to_string(index) + " has " + std::to_string(sample.b_T.size()) +
                                " magnetometers but the settings' belt ([belt] sensor_positions_cm) has " +
                                std::to_string(s_.belt.sensor_positions_m.size()) +
                                ": give the run's belt with --config (docs/config.md)");
  }
  const std::vector<bool>& usable = health_.update(sample, index, &warnings_);
  window_.push_back(sample);
  window_usable_.push_back(usable);
  const auto keep = static_cast<std::size_t>(s_.policy.opt_avg_sample_num);  // >= 1: check_settings
  while (window_.size() > keep) {
    window_.pop_front();
    window_usable_.pop_front();
  }
  if (window_.size() < keep) return std::nullopt;
  if (last_fix_t_ && sample.t_s - *last_fix_t_ < s_.policy.update_loc_interval_s - kTimeEpsilon_s)
    return std::nullopt;
  last_fix_t_ = sample.t_s;

  // Average the window; a sensor is used only if it was healthy in every sample of it.
  const std::size_t n = s_.belt.sensor_positions_m.size();
  std::vector<Vec3> mean(n, Vec3::Zero());
  std::vector<bool> use(n, true);
  double t_mean = 0.0;
  for (std::size_t k = 0; k < window_.size(); ++k) {
    t_mean += window_[k].t_s;
    for (std::size_t i = 0; i < n; ++i) {
      use[i] = use[i] && window_usable_[k][i];
      if (use[i]) mean[i] += window_[k].b_T[i];
    }
  }
  const double w = 1.0 / static_cast<double>(window_.size());
  for (auto& m : mean) m *= w;
  t_mean *= w;
  int n_use = 0;
  for (bool u : use) n_use += u ? 1 : 0;
  if (n_use < s_.health.min_active_sensors) {
    ++stats_.skipped;
    warnings_.push_back("no magnetic fix at belt sample " + std::to_string(index) + ": only " +
                        std::to_string(n_use) + " healthy magnetometers");
    return std::nullopt;
  }
  MagneticFix fix = solve(mean, use, t_mean, index);
  if (!inside_bounds(fix.pose.p_m) || !fix.pose.h.allFinite()) {
    // The box is the workspace: a position outside it is wrong by definition (the unbounded LM polish can
    // run far out), so it is never output. The next LM still starts near it, clamped onto the box.
    if (fix.source == FixSource::kLm) {  // solve() counted it as kept; it is not
      --stats_.lm_fixes;
      stats_.suspect -= fix.suspect ? 1 : 0;
    }
    if (stats_.out_of_bounds++ < kMaxOutOfBoundsWarnings) {
      warnings_.push_back("magnetic fix at belt sample " + std::to_string(index) + " dropped: position (" +
                          std::to_string(fix.pose.p_m.x() * units::kMmPerM) + ", " +
                          std::to_string(fix.pose.p_m.y() * units::kMmPerM) + ", " +
                          std::to_string(fix.pose.p_m.z() * units::kMmPerM) +
                          ") mm is outside the search bounds [optimizer] bounds_lower/bounds_upper");
    }
    if (fix.pose.p_m.allFinite() && fix.pose.h.allFinite()) {
      for (int d = 0; d < 3; ++d) {
        const auto k = static_cast<std::size_t>(d);
        fix.pose.p_m(d) = std::clamp(fix.pose.p_m(d), s_.pso.lower[k], s_.pso.upper[k]);
      }
      last_ = fix;
    }
    return std::nullopt;
  }
  last_ = fix;
  return fix;
}

std::vector<MagneticFix> localize_magnetic(const std::vector<BeltSample>& belt, const MagneticSettings& settings,
                                           std::vector<std::string>* warnings, TrackerStats* stats) {
  MagneticTracker tracker(settings);
  std::vector<MagneticFix> fixes;
  for (std::size_t i = 0; i < belt.size(); ++i) {
    if (auto f = tracker.push(belt[i], i)) fixes.push_back(*f);
    if (warnings != nullptr)
      for (auto& w : tracker.take_warnings()) warnings->push_back(std::move(w));
  }
  if (warnings != nullptr && tracker.stats().out_of_bounds > kMaxOutOfBoundsWarnings)
    warnings->push_back(std::to_string(tracker.stats().out_of_bounds) +
                        " magnetic fixes outside the search bounds were dropped in all (docs/magnetic.md, \"Fix policy\")");
  if (warnings == nullptr) tracker.take_warnings();
  if (stats != nullptr) *stats = tracker.stats();
  return fixes;
}

std::vector<TrackSample> fixes_to_track(const std::vector<MagneticFix>& fixes) {
  std::vector<TrackSample> out;
  out.reserve(fixes.size());
  for (const auto& f : fixes) {
    TrackSample t;
    t.t_s = f.t_s;
    t.p_m = f.pose.p_m;
    t.heading = f.pose.h;
    out.push_back(t);
  }
  return out;
}

}  // namespace wf::golden::magnetic
