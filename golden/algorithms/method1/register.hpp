#pragma once
// Registration of Method 1's localizers with golden/algorithms/localize (called from cli/localizers.cpp).

namespace wf::golden {

/// Registers "odometry-imu" (float): Method 1 with the AHRS chosen by [ahrs] algorithm; and the live
/// "odometry" estimator of `wcefuse capture --localize`.
void register_method1_localizers();

}  // namespace wf::golden
