#pragma once
// Position estimators that run while `wcefuse capture` receives samples (--localize NAME). Built in:
// "odometry", the distance along the capsule axis from camera 0's counts (eq 3.5 with the
// heading left out). Other libraries add methods with register_live_localizer.
#include "host/link/stream_codec.hpp"
#include "golden/common/config/config.hpp"
#include "golden/common/records/units.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace wf::fw {

/// One live estimator: fed every sample in order, asked for a status text now and then.
class LiveLocalizer {
 public:
  virtual ~LiveLocalizer() = default;
  /// Takes the next decoded belt sample.
  virtual void update(const DecodedBelt& sample) = 0;
  /// The current position, as one short human-readable text with units.
  virtual std::string describe() const = 0;
};

/// Makes a fresh estimator.
using LiveLocalizerFactory = std::function<std::unique_ptr<LiveLocalizer>()>;

/// Adds (or replaces) a method under `name`.
void register_live_localizer(const std::string& name, LiveLocalizerFactory factory);

/// Creates the method called `name`; throws std::invalid_argument listing the known names.
std::unique_ptr<LiveLocalizer> make_live_localizer(const std::string& name);

/// Names of every registered method, sorted.
std::vector<std::string> live_localizer_names();

/// Settings of the built-in odometry estimator.
struct OdometrySettings {
  double dx_coef_m = golden::FusionConfig{}.dx_coef * golden::units::kMPerCm;  ///< distance per camera count, m (the thesis's dx_coef)
  std::size_t camera = 0;        ///< camera whose counts are used
};

/// Distance travelled along the capsule axis, m, from the exact per-sample counts.
class OdometryLocalizer : public LiveLocalizer {
 public:
  explicit OdometryLocalizer(OdometrySettings s = {}) : s_(s) {}
  void update(const DecodedBelt& sample) override;
  std::string describe() const override;
  /// Distance so far, m.
  double distance_m() const { return static_cast<double>(counts_) * s_.dx_coef_m; }

 private:
  OdometrySettings s_;
  std::int64_t counts_ = 0;
};

}  // namespace wf::fw
