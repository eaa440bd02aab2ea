#pragma once
// How steadily the thesis's robot arm holds the capsule: the ground truth is the arm's programmed position,
// the capsule (and its magnet) is really a little off it — a random wander about it (hold error) and a lag
// along the last direction of motion (backlash) and a drag lag while it slides the capsule over the surface,
// capped by the grabber's clearance. docs/testbed.md, "Error mechanisms".
#include "golden/common/records/samples.hpp"
#include "golden/testbed/rng.hpp"

namespace wf::golden {

/// Settings of the arm's hold errors ([capsule] holder_*); every default is off.
struct ArmHoldSettings {
  /// RMS per axis of the capsule's wander about its programmed position (stepper/servo hold error, grabber
  /// compliance, bench vibration), m (0: held exactly).
  double jitter_rms_m = 0.0;
  /// Correlation time of the wander, a first-order Gauss-Markov process per axis, s (> 0).
  double jitter_corr_s = 0.2;
  /// Lost motion of the arm's drives at its tip, m: while and after moving, the capsule lags its programmed
  /// position by half of it along the last direction of motion; 0 before the first motion (0: none).
  double backlash_m = 0.0;
  /// Largest drag lag, m: while the arm slides the capsule over the wet surface, the surface's drag tilts the
  /// capsule in the grabber until it rests against the grabber's fingers, so the magnet trails its programmed
  /// position along the motion by at most this (0: none).
  double drag_max_m = 0.0;
  /// Speed at which the drag lag reaches 1 - 1/e of drag_max_m, m/s (> 0): the lag is
  /// drag_max_m * (1 - exp(-speed / drag_speed_mps)) along the motion, and springs back at rest.
  double drag_speed_mps = 0.01;
};

/// The arm's hold errors over one run, one belt sample after another.
class ArmHold {
 public:
  /// For samples `dt_s` apart; draws the wander's start from `rng` (only when the wander is on).
  ArmHold(const ArmHoldSettings& settings, double dt_s, Rng& rng);
  /// Advances to the next sample. `velocity_mps`: the programmed velocity, m/s (any frame); `path_speed_mps`:
  /// the arm's speed along its path, m/s (gut and belt motions are by hand and turn no drive). Draws from
  /// `rng` only when the wander is on.
  void step(const Vec3& velocity_mps, double path_speed_mps, Rng& rng);
  /// The wander at this sample: the capsule minus its programmed position, m (frame of the velocities).
  const Vec3& wander() const { return wander_; }
  /// The backlash lag at this sample, m (same frame).
  const Vec3& lag() const { return lag_; }
  /// The drag lag at this sample, m (same frame; zero at rest).
  const Vec3& drag() const { return drag_; }
  /// True when any hold error is on (the simulator skips the arm otherwise).
  bool active() const { return s_.jitter_rms_m > 0.0 || s_.backlash_m > 0.0 || s_.drag_max_m > 0.0; }

 private:
  ArmHoldSettings s_;
  double keep_ = 0.0;  // exp(-dt / corr): the wander's memory per sample
  double kick_ = 0.0;  // per-sample innovation RMS that keeps the wander's RMS stationary, m
  bool first_ = true;
  Vec3 wander_ = Vec3::Zero();
  Vec3 lag_ = Vec3::Zero();
  Vec3 drag_ = Vec3::Zero();
};

}  // namespace wf::golden
