// Method 1 in the localizer registry.
#include "golden/algorithms/method1/register.hpp"

#include "golden/algorithms/localize/registry.hpp"
#include "golden/algorithms/method1/live_odometry.hpp"
#include "golden/algorithms/method1/method1.hpp"

namespace wf::golden {

void register_method1_localizers() {
  register_localizer(
      "odometry-imu", "float",
      [](const RunData& run, const Config& config, const LocalizeOptions& options) {
        const auto kind = method1::parse_ahrs_kind(config.ahrs.algorithm);
        const auto samples = method1::run_method1(run, config, kind);
        if (options.notes != nullptr && kind != method1::AhrsKind::kMadgwick)  // Madgwick has no rejection
          options.notes->push_back(method1::describe_magnetic_rejection(method1::count_magnetic_rejection(samples),
                                                                        config.capsule.sample_period_s));
        return method1::to_track(samples);
      },
      "Method 1: IMU heading (AHRS) x side-wall camera displacement (eq 3.4-3.6)");
  register_live_localizer(
      "odometry", [] { return std::make_unique<method1::LiveOdometry>(); },
      "distance along the capsule axis from camera 0's counts, as samples arrive (eq 3.5 without heading)");
}

}  // namespace wf::golden
