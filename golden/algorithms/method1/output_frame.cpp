// Method 1's output frame (frame yaw or start-heading alignment, start position).
#include "golden/algorithms/method1/output_frame.hpp"

#include "golden/algorithms/method1/heading.hpp"
#include "golden/common/records/units.hpp"

#include <cmath>

namespace wf::golden::method1 {

OutputFrame output_frame(const std::vector<double>& t_s, const std::vector<Vec3>& headings, const Config& config) {
  OutputFrame f;
  const auto& o = config.odometry;
  f.start_m = Vec3(o.start_position_mm[0], o.start_position_mm[1], o.start_position_mm[2]) * units::kMPerMm;
  f.rotation = axis_angle(Vec3::UnitZ(), o.frame_yaw_deg * units::kDegToRad);
  const Vec3 want(o.start_heading[0], o.start_heading[1], o.start_heading[2]);
  if (want.head<2>().squaredNorm() == 0.0 || headings.empty()) return f;
  // The first heading at or after the end of the start-up ramp (the last one in a shorter run).
  std::size_t k = 0;
  while (k + 1 < headings.size() && t_s[k] - t_s.front() < config.ahrs.initialisation_period_s) ++k;
  const Vec3& h = headings[k];
  if (h.head<2>().squaredNorm() > 0.0)
    f.rotation = axis_angle(Vec3::UnitZ(), std::atan2(want.y(), want.x()) - std::atan2(h.y(), h.x()));
  return f;
}

}  // namespace wf::golden::method1
