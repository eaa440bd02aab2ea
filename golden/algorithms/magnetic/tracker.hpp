#pragma once
// The thesis's fix policy over a stream of belt samples:
//  - a fix every `update_loc_interval_s`, from the mean of the last `opt_avg_sample_num` samples;
//  - the first fix, and the fix after every `max_opt_cycle` LM fixes, is a global PSO search (polished
//    by LM); the others are LM warm-started from the previous fix;
//  - an LM fix that fails (no convergence, residual too large for the model, outside OPT_BOUNDS, or a
//    jump larger than LmSettings::max_jump_m) is redone by PSO. If that PSO fails the checks too, the
//    following LM fixes are kept (flagged suspect) until the next scheduled PSO;
//  - a fix whose position is not finite or lies outside OPT_BOUNDS is never output, suspect or not: it
//    is dropped (TrackerStats::out_of_bounds) and only its position clamped into the box is kept as the
//    next warm start (docs/magnetic.md, "Fix policy").
// Broken sensors are excluded per window (health.hpp).
#include "golden/common/records/samples.hpp"
#include "golden/algorithms/magnetic/dipole.hpp"
#include "golden/algorithms/magnetic/health.hpp"
#include "golden/algorithms/magnetic/settings.hpp"

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace wf::golden::magnetic {

/// How a fix was obtained.
enum class FixSource {
  kPso,          ///< scheduled global search (first fix or after max_opt_cycle LM fixes)
  kLm,           ///< LM warm start from the previous fix
  kPsoFallback,  ///< LM failed; global search instead
};

/// One magnetic fix.
struct MagneticFix {
  double t_s = 0.0;                ///< mean time of the averaged samples, s
  std::size_t last_sample = 0;     ///< index of the newest belt sample in the window
  MagnetPose pose;                 ///< position (m), unit moment, B_T (T*m^3)
  FixSource source = FixSource::kLm;
  double relative_residual = 0.0;  ///< sqrt(E_L / E_L(zero model)), unitless
  int lm_iterations = 0;           ///< LM iterations of this fix
  int active_sensors = 0;          ///< sensors used
  bool suspect = false;            ///< failed the checks even after PSO (kept, but flagged)
};

/// Counters of what the policy did, for reports and tests.
struct TrackerStats {
  int pso_runs = 0;        ///< scheduled PSO fixes
  int lm_fixes = 0;        ///< accepted LM fixes
  int lm_failures = 0;     ///< LM fixes redone by PSO
  int skipped = 0;         ///< windows with too few healthy sensors
  int suspect = 0;         ///< LM fixes kept although they failed the checks (after a suspect PSO)
  int out_of_bounds = 0;   ///< fixes dropped: position not finite or outside OPT_BOUNDS (not in lm_fixes, suspect)
};

/// Streaming magnetic localizer.
class MagneticTracker {
 public:
  /// Uses `settings` (sensor positions, optimizer, policy); PSO seeds derive from settings.seed.
  explicit MagneticTracker(MagneticSettings settings);
  /// Feeds sample `index` of the run; returns a fix when one is due. Throws NonFiniteInput on NaN/inf.
  std::optional<MagneticFix> push(const BeltSample& sample, std::size_t index);
  /// Warnings collected so far (sensor faults, skipped fixes); clears them.
  std::vector<std::string> take_warnings();
  /// What the policy did so far.
  const TrackerStats& stats() const { return stats_; }

 private:
  MagneticFix solve(const std::vector<Vec3>& mean_T, const std::vector<bool>& usable, double t_s,
                    std::size_t index);
  bool acceptable(const MagneticFix& fix, bool check_jump) const;
  bool inside_bounds(const Vec3& p_m) const;

  MagneticSettings s_;
  SensorHealth health_;
  double bt_known_;
  std::deque<BeltSample> window_;
  std::deque<std::vector<bool>> window_usable_;
  std::optional<MagneticFix> last_;
  std::optional<double> last_fix_t_;
  int lm_since_pso_ = 0;
  bool no_fallback_ = false;  // the last PSO failed the checks too: no fallback until the next PSO
  std::uint64_t pso_count_ = 0;
  TrackerStats stats_;
  std::vector<std::string> warnings_;
};

/// Runs the tracker over a whole run; `warnings` (optional) receives every warning.
std::vector<MagneticFix> localize_magnetic(const std::vector<BeltSample>& belt, const MagneticSettings& settings,
                                           std::vector<std::string>* warnings, TrackerStats* stats = nullptr);

/// The fixes as a track (position, heading = moment direction), belt frame.
std::vector<TrackSample> fixes_to_track(const std::vector<MagneticFix>& fixes);

}  // namespace wf::golden::magnetic
