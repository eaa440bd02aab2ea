// Side-wall camera measurement model.
#include "golden/testbed/cameras.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wf::golden {
namespace {
constexpr double kMinRestProjection = 1e-6;  // gravity almost along the capsule axis: no preferred side
}  // namespace

Cameras::Cameras(const CameraSettings& s, Rng& rng)
    : s_(s),
      acc_x_(static_cast<std::size_t>(s.count), 0.0),
      acc_y_(static_cast<std::size_t>(s.count), 0.0),
      last_noise_x_(static_cast<std::size_t>(s.count), 0.0),
      last_noise_y_(static_cast<std::size_t>(s.count), 0.0),
      contact_(static_cast<std::size_t>(s.count), false) {
  for (int i = 0; i < s.count; ++i) scale_.push_back(1.0 + s.scale_bias + rng.normal(s.scale_error_rms));
}

Vec3 Cameras::direction(std::size_t i) const {
  const double phi = s_.first_angle_rad + 2.0 * std::numbers::pi * static_cast<double>(i) / s_.count;
  return Vec3(0.0, std::sin(phi), -std::cos(phi));
}

void Cameras::sample(const CameraInput& in, Rng& noise, std::vector<CameraReport>& out) {
  const auto n = static_cast<std::size_t>(s_.count);
  out.resize(n);
  const double r = 0.5 * in.capsule_diameter_m;
  const double big_r = std::max(0.5 * in.lumen_diameter_m, r);
  const double e = big_r - r;  // the capsule rests on the lowest wall, off the lumen centre by e
  Vec3 rest(0.0, in.down_capsule.y(), in.down_capsule.z());
  const bool has_rest = rest.norm() > kMinRestProjection;
  if (has_rest) rest.normalize();
  // Fouling: slip grows with the wall travelled so far (no extra random draws, so runs without these
  // mechanisms keep their random streams and their files).
  const double slip =
      std::clamp(s_.slip_mean + s_.slip_growth_per_m * travelled_m_ + noise.normal(s_.slip_rms), 0.0, 1.0);
  travelled_m_ += std::abs(in.axial_m);
  // Sticking wall: at each start from rest or reversal the wall first moves with the capsule.
  double axial = in.axial_m;
  const int moving = axial > 0.0 ? 1 : (axial < 0.0 ? -1 : 0);
  if (moving != 0 && moving != last_direction_) stick_left_m_ = in.squeezed ? s_.squeeze_stick_m : s_.stick_m;
  last_direction_ = moving;  // at rest (ds exactly 0) the next move starts afresh
  if (stick_left_m_ > 0.0 && moving != 0) {
    const double absorbed = std::min(stick_left_m_, std::abs(axial));
    stick_left_m_ -= absorbed;
    axial -= static_cast<double>(moving) * absorbed;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 u = direction(i);
    // Distance from the capsule centre to the wall along u: |e*rest + d*u| = R.
    double gap = 0.0;
    if (!in.squeezed && e > 0.0) {
      const double c = has_rest ? u.dot(rest) : 0.0;
      const double d = -e * c + std::sqrt(std::max(big_r * big_r - e * e * (1.0 - c * c), 0.0));
      gap = d - r;
    }
    const bool contact = gap <= s_.focus_gap_m;
    const bool tracking = contact && in.speed_mps <= s_.max_speed_mps;
    contact_[i] = contact;
    CameraReport rep;
    if (tracking) {
      // The wall moves by -axial relative to the camera; the chip reports the capsule's motion (+x).
      // Position noise is white: the increment carries its difference, so it does not drift.
      const double nx = noise.normal(s_.noise_counts_rms);
      const double ny = noise.normal(s_.noise_counts_rms);
      acc_x_[i] += axial * scale_[i] * (1.0 - slip) / s_.count_m + nx - last_noise_x_[i];
      // Rolling by +roll moves the wall by -r*roll along the camera's y (x cross outward normal).
      acc_y_[i] += -r * in.roll_rad * scale_[i] * (1.0 - slip) / s_.count_m + ny - last_noise_y_[i];
      last_noise_x_[i] = nx;
      last_noise_y_[i] = ny;
      const double squal = std::round(s_.squal_contact + noise.normal(s_.squal_rms));
      rep.squal = static_cast<std::uint8_t>(std::clamp(squal, 1.0, 255.0));
    } else {
      acc_x_[i] += noise.normal(s_.out_of_contact_noise_counts_rms);
      acc_y_[i] += noise.normal(s_.out_of_contact_noise_counts_rms);
      rep.squal = 0;
    }
    // Whole counts leave the chip; the fraction stays; beyond the int8 limit the motion is lost.
    const double cx = std::trunc(acc_x_[i]);
    const double cy = std::trunc(acc_y_[i]);
    acc_x_[i] -= cx;
    acc_y_[i] -= cy;
    rep.dx = static_cast<std::int8_t>(std::clamp(cx, -s_.clip_counts, s_.clip_counts));
    rep.dy = static_cast<std::int8_t>(std::clamp(cy, -s_.clip_counts, s_.clip_counts));
    out[i] = rep;
  }
}

}  // namespace wf::golden
