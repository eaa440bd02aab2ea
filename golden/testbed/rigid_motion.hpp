#pragma once
// Rigid disturbances over time: gut motion (the lumen and the capsule in it move together in the body)
// and belt motion (the belt moves on the abdomen). Each event is a translation and a rotation about a
// pivot, scaled by a smooth time profile; events compose in order.
#include "golden/common/records/samples.hpp"

#include <vector>

namespace wf::golden {

/// Time profile of one disturbance event.
enum class RigidKind {
  kShift,      ///< rise to the full offset, hold, then optionally return (fully or partly)
  kBreathing,  ///< periodic 0 -> 1 -> 0 (raised cosine) with a period, like breathing
  kTumble,     ///< rotation at constant rates about x, then y, then z (orientation sweeps)
};

/// One [[gut_motion]] or [[belt_motion]] event. Times in s, lengths in m, angles in rad.
struct RigidEvent {
  RigidKind kind = RigidKind::kShift;
  double start_s = 0.0;            ///< when it begins
  double rise_s = 2.0;             ///< shift: time to reach the full offset
  double hold_s = 0.0;             ///< shift: time at the full offset before returning
  double return_s = 0.0;           ///< shift: time to return; 0 = stays displaced
  double return_fraction = 1.0;    ///< shift: part of the offset taken back (1 = back to the start)
  double period_s = 4.0;           ///< breathing: period
  double duration_s = -1.0;        ///< breathing / tumble: how long; < 0 = until the end of the run
  Vec3 translation_m = Vec3::Zero();   ///< full translation
  Vec3 rotation_rad = Vec3::Zero();    ///< full rotation as a rotation vector (axis * angle)
  Vec3 rates_rad_s = Vec3::Zero();     ///< tumble: rotation rates about x, y, z
  Vec3 pivot_m = Vec3::Zero();         ///< centre of the rotation
};

/// A rigid transform p -> R p + d.
struct Rigid {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Vec3 d = Vec3::Zero();
  /// Applies the transform to a point.
  Vec3 apply(const Vec3& p) const { return R * p + d; }
  /// Applies the inverse transform to a point.
  Vec3 inverse_apply(const Vec3& p) const { return R.transpose() * (p - d); }
};

/// A sequence of events; pose(t) is their composition at time t.
class RigidMotion {
 public:
  RigidMotion() = default;
  /// Takes the events; `run_end_s` is where open-ended events stop.
  RigidMotion(std::vector<RigidEvent> events, double run_end_s);
  /// Composed transform at time t (identity when there are no events).
  Rigid pose(double t) const;
  /// True when any event is under way at time t (a disturbance window).
  bool active(double t) const;
  /// True when there are no events.
  bool empty() const { return events_.empty(); }

 private:
  std::vector<RigidEvent> events_;
  double run_end_s_ = 0.0;
};

}  // namespace wf::golden
