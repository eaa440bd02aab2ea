// Camera selection / combination for D_mx (eq 3.5).
#include "golden/algorithms/method1/odometry.hpp"

#include <algorithm>

namespace wf::golden::method1 {

CameraDisplacement combine_cameras(const std::vector<CameraReport>& cameras, const OdometryConfig& settings,
                                   double m_per_count) {
  CameraDisplacement out;
  // At most a handful of cameras: a fixed buffer keeps this allocation-free.
  constexpr std::size_t kMaxCameras = 16;
  std::array<int, kMaxCameras> dx{};
  int best_squal = -1;
  int best_dx = 0;
  std::size_t n = 0;
  for (const auto& c : cameras) {
    if (c.squal < settings.min_squal || n == kMaxCameras) continue;
    dx[n++] = c.dx;
    if (c.squal > best_squal) {
      best_squal = c.squal;
      best_dx = c.dx;
    }
  }
  out.cameras_in_contact = static_cast<int>(n);
  if (n == 0) return out;
  double counts = 0.0;
  if (settings.combine == "best") {
    counts = best_dx;
  } else if (settings.combine == "median") {
    std::sort(dx.begin(), dx.begin() + static_cast<std::ptrdiff_t>(n));
    counts = (n % 2) ? dx[n / 2] : 0.5 * (dx[n / 2 - 1] + dx[n / 2]);
  } else {
    int sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += dx[i];
    counts = static_cast<double>(sum) / static_cast<double>(n);
  }
  out.d_mx_m = counts * m_per_count;
  return out;
}

}  // namespace wf::golden::method1
