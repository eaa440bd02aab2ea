// The live odometry estimator: a running sum of one camera's counts.
#include "golden/algorithms/method1/live_odometry.hpp"

#include <fmt/core.h>

namespace wf::golden::method1 {

void LiveOdometry::update(const BeltSample& sample) {
  if (s_.camera < sample.cameras.size()) counts_ += sample.cameras[s_.camera].dx;
}

std::string LiveOdometry::describe() const {
  return fmt::format("odometry {:.1f} mm ({} counts)", distance_m() * units::kMmPerM, counts_);
}

}  // namespace wf::golden::method1
