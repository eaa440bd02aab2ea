// Capsule pose in the lumen, body and belt frames.
#include "golden/testbed/kinematics.hpp"

#include <cmath>

namespace wf::golden {
namespace {
constexpr double kVerticalTangent = 1e-3;  // |up - (up.t) t| below this: tangent is vertical
}  // namespace

Kinematics::Kinematics(const Scenario& sc, Rng& motion_rng)
    : path_(make_path(sc.path)),
      motion_(sc.motion, sc.capsule.start_arc_m, path_->length(), sc.capsule.roll0_rad, motion_rng),
      gut_(sc.gut_motion, sc.info.duration_s),
      belt_(sc.belt_motion, sc.info.duration_s) {}

Eigen::Matrix3d Kinematics::attitude(const Vec3& t, double roll) {
  Vec3 z = Vec3::UnitZ() - t.z() * t;
  if (z.norm() < kVerticalTangent) z = Vec3::UnitY() - t.y() * t;  // vertical path: face +y instead
  z.normalize();
  const Vec3 y = z.cross(t);
  Eigen::Matrix3d frame;
  frame.col(0) = t;
  frame.col(1) = y;
  frame.col(2) = z;
  return frame * Eigen::AngleAxisd(roll, Vec3::UnitX()).toRotationMatrix();
}

CapsulePose Kinematics::at(double t) const {
  CapsulePose out;
  out.s = motion_.arc(t);
  out.roll = motion_.roll(t);
  const PathPoint pp = path_->at(out.s);
  const Eigen::Matrix3d r_lumen = attitude(pp.t, out.roll);
  const Rigid g = gut_.pose(t);
  out.belt = belt_.pose(t);
  out.p_lumen = pp.p;
  out.p_body = g.apply(pp.p);
  out.R_body = g.R * r_lumen;
  out.p_belt = out.belt.inverse_apply(out.p_body);
  out.R_belt = out.belt.R.transpose() * out.R_body;
  return out;
}

}  // namespace wf::golden
