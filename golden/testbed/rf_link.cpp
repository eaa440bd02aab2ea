// Gilbert-Elliott burst-loss channel with a distance-dependent stationary loss.
#include "golden/testbed/rf_link.hpp"

#include <algorithm>

namespace wf::golden {

double link_loss_at(const RfLinkSettings& s, double distance_m) {
  const auto& x = s.table_distance_m;
  const auto& y = s.table_loss;
  double loss = 0.0;
  if (x.size() == 1) {
    loss = y[0];
  } else if (!x.empty()) {
    std::size_t i = 1;
    while (i + 1 < x.size() && distance_m > x[i]) ++i;
    if (distance_m <= x[0]) {
      loss = y[0];
    } else {
      const double f = (distance_m - x[i - 1]) / (x[i] - x[i - 1]);
      loss = y[i - 1] + f * (y[i] - y[i - 1]);
    }
  }
  return std::clamp(loss + s.extra_loss, 0.0, 1.0);
}

bool RfLink::deliver(double distance_m, Rng& rng) {
  const double loss = link_loss_at(s_, distance_m);
  if (loss <= 0.0) {
    bad_ = false;
    return true;
  }
  if (loss >= 1.0) {
    bad_ = true;
    return false;
  }
  // Stationary P(bad) = p_gb / (p_gb + p_bg) = loss, with mean burst 1 / p_bg.
  const double p_bg = 1.0 / std::max(s_.mean_burst_frames, 1.0);
  const double p_gb = std::min(loss * p_bg / (1.0 - loss), 1.0);
  const double u = rng.uniform();
  bad_ = bad_ ? (u >= p_bg) : (u < p_gb);
  return !bad_;
}

std::vector<CameraReport> belt_cameras(const CapsuleSample& frame) {
  return frame.delivered ? frame.cameras : std::vector<CameraReport>(frame.cameras.size());
}

}  // namespace wf::golden
