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

void BeltMagnetometers::measure(const CylinderMagnet* magnet, const Vec3& magnet_pos_belt, const Vec3& axis_belt,
                                const Rigid& belt_pose, const AmbientField& ambient, double t, Rng& noise,
                                std::vector<Vec3>& out) const {
  out.resize(actual_positions_.size());
  for (std::size_t i = 0; i < actual_positions_.size(); ++i) {
    const Vec3& p = actual_positions_[i];
    Vec3 b = belt_pose.R.transpose() * ambient.at(belt_pose.apply(p), t);
    if (magnet != nullptr) b += cylinder_field(*magnet, axis_belt, p - magnet_pos_belt);
    Vec3 m = ideal_reading(i, b);
    for (int k = 0; k < 3; ++k) m[k] = quantize(m[k] + noise.normal(s_.noise_rms_T), s_.lsb_T, s_.full_scale_T);
    out[i] = m;
  }
}

}  // namespace wf::golden
