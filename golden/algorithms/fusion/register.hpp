#pragma once
// Registration of Method 2's localizers with golden/algorithms/localize (called from cli/localizers.cpp), and the
// translation of the typed configuration ([fusion] [belt] [magnet] [optimizer] [calibration]) into
// Method 2's settings.
#include "golden/common/config/config.hpp"
#include "golden/algorithms/fusion/methods.hpp"

namespace wf::golden {

/// Registers "magnetic", "magnetofuse" and "odometry-mag" (float).
void register_method2_localizers();

/// Method 2's settings from the configuration (cm -> m, ms -> s; thesis units in the file).
fusion::Method2Settings method2_settings_from(const Config& config);


}  // namespace wf::golden
