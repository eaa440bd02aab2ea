#pragma once
// Broken-magnetometer detection: a missing, stuck or saturated sensor is excluded from the fix with a
// warning; non-finite input is an error that names the sample and its belt.csv line.
#include "golden/common/records/samples.hpp"
#include "golden/algorithms/magnetic/settings.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace wf::golden::magnetic {

/// Why a sensor is not used.
enum class SensorFault {
  kNone,
  kMissing,    ///< no reading in the sample, or exactly (0, 0, 0) (a dead I2C device reads zeros)
  kStuck,      ///< bit-identical readings for HealthSettings::stuck_samples while other sensors changed
  kSaturated,  ///< an axis at the range limit: the reading is clipped, hence wrong
};

/// Name of a fault for messages.
const char* fault_name(SensorFault f);

/// A belt sample held a NaN or infinity: the input is rejected.
struct NonFiniteInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Throws NonFiniteInput naming the sample index and its belt.csv line (header = line 1) if any field
/// of `sample` is not finite.
void check_finite(const BeltSample& sample, std::size_t sample_index);

/// Streaming per-sensor health state over a run.
class SensorHealth {
 public:
  /// `n_sensors` magnetometers with range `full_scale_T`.
  SensorHealth(int n_sensors, double full_scale_T, const HealthSettings& settings);
  /// Updates with the next sample and returns, per sensor, whether it is usable in this sample.
  /// Appends a warning to `warnings` when a sensor becomes faulty or recovers.
  const std::vector<bool>& update(const BeltSample& sample, std::size_t sample_index,
                                  std::vector<std::string>* warnings);
  /// Current fault of sensor `i`.
  SensorFault fault(int i) const { return track_[static_cast<std::size_t>(i)].fault; }

 private:
  // What the health check remembers of one magnetometer between samples.
  struct Track {
    Vec3 prev = Vec3::Zero();                 // last reading, T
    bool have_prev = false;                   // a reading has been seen
    int same_count = 0;                       // samples unchanged while others changed
    SensorFault fault = SensorFault::kNone;   // fault in the last sample
    int warn_count = 0;                       // warnings issued for this sensor
  };
  HealthSettings s_;
  double saturation_T_;
  std::vector<Track> track_;
  std::vector<bool> usable_;
};

}  // namespace wf::golden::magnetic
