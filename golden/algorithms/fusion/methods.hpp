#pragma once
// The three Method 2 localizers over a run's belt samples (belt frame):
//   magnetic      one row per magnetic fix (PSO / LM, golden/algorithms/magnetic)
//   magnetofuse   one row per belt sample: the fixes fused with camera odometry along the moment
//   odometry-mag  one row per belt sample: camera odometry along the moment, started at the first fix
#include "golden/common/records/samples.hpp"
#include "golden/algorithms/fusion/magnetofuse.hpp"
#include "golden/algorithms/magnetic/settings.hpp"
#include "golden/algorithms/magnetic/tracker.hpp"

#include <string>
#include <vector>

namespace wf::golden::fusion {

/// Which Method 2 track.
enum class Method2 { kMagnetic, kMagnetOFuse, kOdometryMag };

/// Everything Method 2 needs.
struct Method2Settings {
  magnetic::MagneticSettings magnetic = magnetic::thesis_magnetic_settings();
  MagnetOFuseSettings fusion;
};

/// Runs the magnetic solver over `belt` and builds the requested track. Sensor warnings go to `warnings`
/// (optional); `stats` (optional) receives the fix policy's counters.
std::vector<TrackSample> localize_method2(const std::vector<BeltSample>& belt, const Method2Settings& settings,
                                          Method2 method, std::vector<std::string>* warnings = nullptr,
                                          magnetic::TrackerStats* stats = nullptr);

/// The fusion's view of one solver fix.
MagFix mag_fix(const magnetic::MagneticFix& fix);

/// The fusion's view of the solver's fixes, and the belt sample at which each became available.
void fixes_for_fusion(const std::vector<magnetic::MagneticFix>& fixes, std::vector<MagFix>* out,
                      std::vector<std::size_t>* available_at);

}  // namespace wf::golden::fusion
