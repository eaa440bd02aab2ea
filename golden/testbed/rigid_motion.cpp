// Smooth rigid disturbance profiles and their composition.
#include "golden/testbed/rigid_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wf::golden {
namespace {

/// Raised-cosine step from 0 (x <= 0) to 1 (x >= 1): continuous speed at both ends.
double smooth_step(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return 0.5 * (1.0 - std::cos(std::numbers::pi * x));
}

double event_end(const RigidEvent& e, double run_end) {
  if (e.kind == RigidKind::kShift) return e.start_s + e.rise_s + e.hold_s + e.return_s;
  return e.duration_s < 0.0 ? run_end : e.start_s + e.duration_s;
}

/// Fraction of the full offset applied at time t for shift and breathing events.
double profile(const RigidEvent& e, double t, double run_end) {
  const double tau = t - e.start_s;
  if (tau <= 0.0) return 0.0;
  if (e.kind == RigidKind::kBreathing) {
    const double end = event_end(e, run_end) - e.start_s;
    // Stop at the end of the last whole breath, so the gut comes back to rest.
    const double whole = std::floor(end / e.period_s) * e.period_s;
    if (tau >= whole) return 0.0;
    return 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * tau / e.period_s));
  }
  const double up = e.rise_s > 0.0 ? smooth_step(tau / e.rise_s) : 1.0;
  if (e.return_s <= 0.0) return up;
  const double back_tau = tau - e.rise_s - e.hold_s;
  return up - e.return_fraction * smooth_step(back_tau / e.return_s);
}

Eigen::Matrix3d rotation(const Vec3& rotvec) {
  const double angle = rotvec.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotvec / angle).toRotationMatrix();
}

}  // namespace

RigidMotion::RigidMotion(std::vector<RigidEvent> events, double run_end_s)
    : events_(std::move(events)), run_end_s_(run_end_s) {}

Rigid RigidMotion::pose(double t) const {
  Rigid total;
  for (const auto& e : events_) {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Vec3 d = Vec3::Zero();
    if (e.kind == RigidKind::kTumble) {
      const double tau = std::clamp(t - e.start_s, 0.0, event_end(e, run_end_s_) - e.start_s);
      R = rotation(Vec3::UnitZ() * (e.rates_rad_s.z() * tau)) * rotation(Vec3::UnitY() * (e.rates_rad_s.y() * tau)) *
          rotation(Vec3::UnitX() * (e.rates_rad_s.x() * tau));
    } else {
      const double f = profile(e, t, run_end_s_);
      if (f == 0.0) continue;
      R = rotation(f * e.rotation_rad);
      d = f * e.translation_m;
    }
    // p -> pivot + R (p - pivot) + d, applied after the earlier events.
    const Vec3 offset = e.pivot_m - R * e.pivot_m + d;
    total.R = R * total.R;
    total.d = R * total.d + offset;
  }
  return total;
}

bool RigidMotion::active(double t) const {
  return std::any_of(events_.begin(), events_.end(), [&](const RigidEvent& e) {
    return t >= e.start_s && t <= event_end(e, run_end_s_);
  });
}

}  // namespace wf::golden
