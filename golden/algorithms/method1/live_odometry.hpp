#pragma once
// The live odometry estimator of `wcefuse capture --localize odometry`: the distance along the capsule
// axis from one camera's counts (eq 3.5 with the heading left out), updated as belt samples arrive.
#include "golden/algorithms/localize/registry.hpp"
#include "golden/common/config/config.hpp"
#include "golden/common/records/units.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace wf::golden::method1 {

/// Settings of the live odometry estimator.
struct LiveOdometrySettings {
  double dx_coef_m = FusionConfig{}.dx_coef * units::kMPerCm;  ///< distance per camera count, m (dx_coef)
  std::size_t camera = 0;                                       ///< camera whose counts are used
};

/// Distance travelled along the capsule axis, m, from the exact per-sample counts.
class LiveOdometry : public LiveLocalizer {
 public:
  explicit LiveOdometry(LiveOdometrySettings s = {}) : s_(s) {}
  void update(const BeltSample& sample) override;
  std::string describe() const override;
  /// Distance so far, m.
  double distance_m() const { return static_cast<double>(counts_) * s_.dx_coef_m; }

 private:
  LiveOdometrySettings s_;
  std::int64_t counts_ = 0;
};

}  // namespace wf::golden::method1
