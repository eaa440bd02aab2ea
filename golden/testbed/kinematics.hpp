#pragma once
// The testbed's kinematics: where the capsule is and how it is oriented at any time, in the lumen,
// body and belt frames (TruthSample). The capsule's long axis (its x axis, also the magnet axis) follows
// the path tangent; its z axis points as far up (body +z) as the tangent allows; then it rolls about x.
#include "golden/testbed/motion.hpp"
#include "golden/testbed/path.hpp"
#include "golden/testbed/rigid_motion.hpp"
#include "golden/testbed/scenario.hpp"

#include <memory>

namespace wf::golden {

/// The capsule's pose at one instant in every frame.
struct CapsulePose {
  double s = 0.0;                 ///< arc position on the path, m
  double roll = 0.0;              ///< roll about the long axis, rad
  Vec3 p_lumen = Vec3::Zero();
  Vec3 p_body = Vec3::Zero();
  Vec3 p_belt = Vec3::Zero();
  Eigen::Matrix3d R_body = Eigen::Matrix3d::Identity();  ///< capsule frame -> body frame
  Eigen::Matrix3d R_belt = Eigen::Matrix3d::Identity();  ///< capsule frame -> belt frame
  Rigid belt;                     ///< belt frame -> body frame
};

/// Path, capsule motion, gut motion and belt motion of one scenario.
class Kinematics {
 public:
  /// Builds the path and compiles the motion; `motion_rng` draws random (burst) segments.
  Kinematics(const Scenario& scenario, Rng& motion_rng);
  /// The pose at time t.
  CapsulePose at(double t) const;
  /// Capsule frame -> lumen frame for a tangent and a roll angle.
  static Eigen::Matrix3d attitude(const Vec3& tangent, double roll);
  /// The compiled capsule motion.
  const ArcMotion& motion() const { return motion_; }
  /// The centre line.
  const Path& path() const { return *path_; }
  /// Gut motion (lumen frame -> body frame).
  const RigidMotion& gut() const { return gut_; }
  /// Belt motion (belt frame -> body frame).
  const RigidMotion& belt() const { return belt_; }

 private:
  std::unique_ptr<Path> path_;
  ArcMotion motion_;
  RigidMotion gut_;
  RigidMotion belt_;
};

}  // namespace wf::golden
