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

/// Applies the belt's [calibration] to a copy of `belt`: the soft iron first (belt_mag_s, belt_mag_b_uT:
/// S·raw + b per sensor, eq 5.10), then belt_offsets_uT (the offset equalizer, added per sensor).
std::vector<BeltSample> equalized_belt(const std::vector<BeltSample>& belt, const CalibrationConfig& calibration);

}  // namespace wf::golden
