// Geomagnetic field with gradient and slowly varying interference.
#include "golden/testbed/ambient_field.hpp"

#include "golden/testbed/magnet_field.hpp"

#include <cmath>
#include <numbers>

namespace wf::golden {

AmbientField::AmbientField(const AmbientFieldSettings& s, Rng& rng) : s_(s) {
  const double h = s.intensity_T * std::cos(s.inclination_rad);
  earth_ = Vec3(h * std::cos(s.declination_rad), h * std::sin(s.declination_rad),
                -s.intensity_T * std::sin(s.inclination_rad));
  // A curl- and divergence-free gradient (the field of distant sources): symmetric and traceless.
  Eigen::Matrix3d g;
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      g(i, j) = rng.normal(s.gradient_T_per_m);
      g(j, i) = g(i, j);
    }
  }
  g -= (g.trace() / 3.0) * Eigen::Matrix3d::Identity();
  gradient_ = g;
  const int n = s.interference_components;
  const double per_axis = n > 0 ? s.interference_rms_T * std::sqrt(2.0 / n) : 0.0;  // sinusoid RMS = A/sqrt2
  for (int i = 0; i < n; ++i) {
    Component c;
    c.amplitude = Vec3(rng.normal(per_axis), rng.normal(per_axis), rng.normal(per_axis));
    c.gradient_dir = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
    // Log-uniform periods between the bounds.
    const double lp = rng.uniform(std::log(s.interference_period_min_s), std::log(s.interference_period_max_s));
    c.omega = 2.0 * std::numbers::pi / std::exp(lp);
    c.phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
    components_.push_back(c);
  }
  if (s.mains_rms_T > 0.0) {  // drawn last and only when present: runs without it keep their streams
    mains_amplitude_ = std::sqrt(2.0) * s.mains_rms_T * Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
    mains_phase_ = rng.uniform(0.0, 2.0 * std::numbers::pi);
  }
}

Vec3 AmbientField::at(const Vec3& p, double t) const {
  const Vec3 dp = p - s_.reference_m;
  Vec3 b = earth_ + gradient_ * dp;
  for (const auto& c : components_) {
    const double spatial = 1.0 + s_.interference_gradient_per_m * c.gradient_dir.dot(dp);
    b += (std::sin(c.omega * t + c.phase) * spatial) * c.amplitude;
  }
  if (s_.mains_rms_T > 0.0) b += std::sin(2.0 * std::numbers::pi * s_.mains_hz * t + mains_phase_) * mains_amplitude_;
  if (!s_.disturbances.empty()) b += disturbance_at(p);
  return b;
}

Vec3 AmbientField::disturbance_at(const Vec3& p) const {
  Vec3 b = Vec3::Zero();
  for (const auto& d : s_.disturbances) b += dipole_field(d.moment_Am2, p - d.position_m);  // eq 5.1's dipole
  return b;
}

}  // namespace wf::golden
