// The robot arm's hold errors (wander, backlash and drag lag).
#include "golden/testbed/arm_hold.hpp"

#include <cmath>

namespace wf::golden {

namespace {
// Below this speed along its path the arm counts as at rest and the backlash keeps the direction of the
// last motion (the motion profiles' ramps pass it within a few ms), m/s.
constexpr double kMovingSpeed_mps = 1e-4;
}  // namespace

ArmHold::ArmHold(const ArmHoldSettings& s, double dt_s, Rng& rng) : s_(s) {
  keep_ = std::exp(-dt_s / s_.jitter_corr_s);
  kick_ = s_.jitter_rms_m * std::sqrt(1.0 - keep_ * keep_);
  // The wander starts from its stationary distribution, so the run's first seconds are like the rest.
  if (s_.jitter_rms_m > 0.0)
    wander_ = Vec3(rng.normal(s_.jitter_rms_m), rng.normal(s_.jitter_rms_m), rng.normal(s_.jitter_rms_m));
}

void ArmHold::step(const Vec3& velocity_mps, double path_speed_mps, Rng& rng) {
  if (s_.jitter_rms_m > 0.0 && !first_)
    wander_ = keep_ * wander_ + Vec3(rng.normal(kick_), rng.normal(kick_), rng.normal(kick_));
  first_ = false;
  const double speed = velocity_mps.norm();
  if (s_.backlash_m > 0.0 && path_speed_mps > kMovingSpeed_mps && speed > 0.0)
    lag_ = (-0.5 * s_.backlash_m / speed) * velocity_mps;
  // The drag grows with the sliding speed and is capped by the grabber's clearance; with no drive turning
  // (at rest, or moved by hand) nothing slides and the capsule springs back.
  drag_ = Vec3::Zero();
  if (s_.drag_max_m > 0.0 && path_speed_mps > kMovingSpeed_mps && speed > 0.0) {
    const double d = s_.drag_max_m * (1.0 - std::exp(-path_speed_mps / s_.drag_speed_mps));
    drag_ = (-d / speed) * velocity_mps;
  }
}

}  // namespace wf::golden
