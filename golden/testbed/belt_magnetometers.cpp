// Belt magnetometer array measurement model.
#include "golden/testbed/belt_magnetometers.hpp"
#include "golden/common/config/config.hpp"
#include "golden/common/records/units.hpp"

#include <algorithm>
#include <cmath>

namespace wf::golden {

std::vector<Vec3> thesis_belt_positions_m() {
  // The thesis's belt is the configuration's default belt (Fig 5.12), stated once in golden/common/config.
  std::vector<Vec3> out;
  for (const auto& p : BeltConfig{}.sensor_positions_cm)
    out.emplace_back(p[0] * units::kMPerCm, p[1] * units::kMPerCm, p[2] * units::kMPerCm);
  return out;
}

double quantize(double value, double lsb, double full_scale) {
  const double v = std::clamp(value, -full_scale, full_scale);
  return std::round(v / lsb) * lsb;
}

namespace {
Eigen::Matrix3d small_rotation(const Vec3& rotvec) {
  const double angle = rotvec.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotvec / angle).toRotationMatrix();
}
}  // namespace

BeltMagnetometers::BeltMagnetometers(const BeltMagnetometerSettings& s, Rng& rng) : s_(s) {
  for (const auto& p : s.positions_m) {
    actual_positions_.push_back(p + Vec3(rng.normal(s.position_error_m), rng.normal(s.position_error_m),
                                         rng.normal(s.position_error_m)));
    const Vec3 rot(rng.normal(s.misalignment_rad), rng.normal(s.misalignment_rad), rng.normal(s.misalignment_rad));
    const Vec3 gain(1.0 + rng.normal(s.gain_error), 1.0 + rng.normal(s.gain_error), 1.0 + rng.normal(s.gain_error));
    // The sensor's axes are rotated by the misalignment; each axis then has its own gain.
    response_.push_back(gain.asDiagonal() * small_rotation(rot).transpose());
    offsets_.emplace_back(rng.normal(s.offset_rms_T), rng.normal(s.offset_rms_T), rng.normal(s.offset_rms_T));
  }
}

void BeltMagnetometers::measure(const MagnetView& mv, const Rigid& belt_pose, const AmbientField& ambient, double t,
                                Rng& noise, std::vector<Vec3>& out) const {
  const std::size_t n = actual_positions_.size();
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = actual_positions_[i];
    // How old this sensor's conversion is when the scan completes; the age draw only happens with a
    // finite data rate, so runs without these mechanisms keep their noise stream.
    double age_s = s_.transfer_latency_s + static_cast<double>(n - 1 - i) * s_.read_interval_s;
    if (s_.odr_hz > 0.0) age_s += noise.uniform(0.0, 1.0 / s_.odr_hz);
    const double ti = t - age_s;
    Vec3 b = belt_pose.R.transpose() * ambient.at(belt_pose.apply(p), ti);
    if (mv.magnet != nullptr) {
      if (age_s > 0.0) {
        const Vec3 pos = mv.position_m - age_s * mv.velocity_mps;
        const Vec3 axis = (mv.axis - age_s * mv.axis_rate_per_s).normalized();
        b += cylinder_field(*mv.magnet, axis, p - pos);
      } else {
        b += cylinder_field(*mv.magnet, mv.axis, p - mv.position_m);
      }
    }
    Vec3 m = ideal_reading(i, b);
    for (int k = 0; k < 3; ++k) m[k] = quantize(m[k] + noise.normal(s_.noise_rms_T), s_.lsb_T, s_.full_scale_T);
    out[i] = m;
  }
}

}  // namespace wf::golden
