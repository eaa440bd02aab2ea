#pragma once
// The capsule's 433 MHz RF link: frame loss versus distance after thesis Table 4.1, in bursts
// (a two-state Gilbert-Elliott channel whose stationary loss equals the table's).
#include "golden/common/records/samples.hpp"
#include "golden/testbed/rng.hpp"

#include <vector>

namespace wf::golden {

/// Settings of the link ([link]).
struct RfLinkSettings {
  /// Distance (m) -> loss fraction; default: thesis Table 4.1, minced meat (0.3, 3, 5 m: 100 %
  /// delivered; 10 m: 80 %). Linear in between, extrapolated beyond the last point, clipped to [0, 1].
  std::vector<double> table_distance_m{0.3, 3.0, 5.0, 10.0};
  std::vector<double> table_loss{0.0, 0.0, 0.0, 0.2};
  double extra_loss = 0.0;          ///< loss added everywhere (interference), fraction
  double mean_burst_frames = 3.0;   ///< mean length of a run of lost frames (>= 1)
  double logger_x_m = 0.05;         ///< data-logger position in the belt frame, m
  double logger_y_m = 0.05;
  double logger_z_m = 0.0;
};

/// Loss fraction at `distance_m` from the settings' table.
double link_loss_at(const RfLinkSettings& settings, double distance_m);

/// The Gilbert-Elliott channel state.
class RfLink {
 public:
  /// Starts in the good state.
  explicit RfLink(const RfLinkSettings& settings) : s_(settings) {}
  /// True when the next frame, sent from `distance_m`, arrives. Advances the channel state.
  bool deliver(double distance_m, Rng& rng);

 private:
  RfLinkSettings s_;
  bool bad_ = false;
};

/// The camera counts the belt merges from a capsule frame: the frame's reports when the link delivered
/// it, zero reports (no counts, no wall contact) when it was lost.
std::vector<CameraReport> belt_cameras(const CapsuleSample& frame);

}  // namespace wf::golden
