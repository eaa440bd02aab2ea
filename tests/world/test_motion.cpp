// Paths are parametrized by arc length; motion segments move the capsule where they say; rigid
// disturbances rise, hold and return as configured.
#include "golden/testbed/motion.hpp"
#include "golden/testbed/path.hpp"
#include "golden/testbed/rigid_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wf::golden {
namespace {

/// Sum of chords over n steps along the path (tends to the arc length).
double chord_length(const Path& p, int n) {
  double sum = 0.0;
  Vec3 prev = p.at(0.0).p;
  for (int i = 1; i <= n; ++i) {
    const Vec3 cur = p.at(p.length() * i / n).p;
    sum += (cur - prev).norm();
    prev = cur;
  }
  return sum;
}

/// The path is parametrized by arc length: the chords over a fine subdivision add up to its length, and
/// the finite-difference tangent has unit length and agrees with the reported one.
void expect_arc_parametrized(const Path& p) {
  EXPECT_NEAR(chord_length(p, 20000), p.length(), 1e-7);
  for (int i = 1; i < 50; ++i) {
    const double s = p.length() * i / 50.0;
    const double h = 1e-6;
    const Vec3 fd = (p.at(s + h).p - p.at(s - h).p) / (2.0 * h);
    EXPECT_NEAR(fd.norm(), 1.0, 1e-6) << "s " << s;
    EXPECT_NEAR((fd.normalized() - p.at(s).t).norm(), 0.0, 1e-6) << "s " << s;
  }
}

TEST(Path, LineArcLength) {
  const PathSettings s{.length_m = 0.3};
  const auto p = make_path(s);
  EXPECT_DOUBLE_EQ(p->length(), 0.3);
  EXPECT_NEAR((p->at(0.1).p - s.start_m).norm(), 0.1, 1e-15);
}

TEST(Path, PolylineWithRoundedCorners) {
  const PathSettings s{.kind = PathKind::kPolyline,
                       .points_m = {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.1, 0.1, 0)},
                       .corner_radius_m = 0.01};
  const auto p = make_path(s);
  // Two legs shortened by the fillet's tangent length r, plus a quarter circle.
  EXPECT_NEAR(p->length(), 0.2 - 2 * 0.01 + 0.5 * std::numbers::pi * 0.01, 1e-12);
  EXPECT_NEAR((p->at(p->length()).p - s.points_m.back()).norm(), 0.0, 1e-12);
  expect_arc_parametrized(*p);
}

TEST(Path, HelixArcLength) {
  const PathSettings s{.kind = PathKind::kHelix, .radius_m = 0.04, .pitch_m = 0.02, .turns = 1.5};
  const auto p = make_path(s);
  EXPECT_NEAR(p->length(), 1.5 * std::hypot(2 * std::numbers::pi * 0.04, 0.02), 1e-12);
  EXPECT_NEAR(p->at(p->length()).p.z() - p->at(0).p.z(), 0.03, 1e-12);
  expect_arc_parametrized(*p);
}

TEST(Path, SplinePassesThroughItsPoints) {
  const PathSettings s{
      .kind = PathKind::kSpline,
      .points_m = {Vec3(0, 0, 0.06), Vec3(0.03, 0.07, 0.08), Vec3(0.06, 0.03, 0.09), Vec3(0.11, 0.1, 0.06)}};
  const auto p = make_path(s);
  EXPECT_NEAR((p->at(0).p - s.points_m.front()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p->at(p->length()).p - s.points_m.back()).norm(), 0.0, 1e-12);
  expect_arc_parametrized(*p);
}

/// The segment compiled alone, starting at `s_start` on a path of `path_length` (m), no initial roll.
ArcMotion compile(const MotionSegment& m, double s_start = 0.0, double path_length = 1.0) {
  Rng rng(1);
  return ArcMotion({m}, s_start, path_length, 0.0, rng);
}

TEST(Motion, ConstantMoveTakesDistanceOverSpeedPlusRamp) {
  const ArcMotion a = compile({.kind = MotionKind::kConstant, .distance_m = 0.15, .speed_mps = 0.01, .ramp_s = 0.2});
  EXPECT_NEAR(a.end_time(), 15.2, 1e-12);
  EXPECT_NEAR(a.arc(15.2), 0.15, 1e-12);
  EXPECT_NEAR(a.arc(7.6), 0.075, 1e-12);  // symmetric profile
  // Cruise speed in the middle.
  EXPECT_NEAR((a.arc(8.0) - a.arc(7.0)) / 1.0, 0.01, 1e-12);
}

TEST(Motion, PeristalsisNetAndTravelled) {
  const ArcMotion a =
      compile({.kind = MotionKind::kPeristalsis, .distance_m = 0.04, .back_m = 0.01, .cycles = 5});
  EXPECT_NEAR(a.arc(a.end_time()), 0.15, 1e-12);
  EXPECT_NEAR(a.travelled(a.end_time()), 0.25, 1e-12);
}

TEST(Motion, ScriptedHitsItsKnotsAndStaysOnThePath) {
  const ArcMotion a =
      compile({.kind = MotionKind::kScripted, .times_s = {0.0, 2.0, 5.0, 6.0}, .arc_m = {0.0, 0.03, 0.01, 0.5}}, 0.02, 0.1);
  EXPECT_NEAR(a.arc(2.0), 0.05, 1e-12);
  EXPECT_NEAR(a.arc(5.0), 0.03, 1e-12);
  EXPECT_NEAR(a.arc(6.0), 0.1, 1e-12);  // clipped at the end of the path
}

TEST(RigidMotion, ShiftReturnsByItsFraction) {
  const RigidEvent e{.start_s = 1.0, .rise_s = 2.0, .hold_s = 1.0, .return_s = 2.0, .return_fraction = 0.5,
                     .translation_m = Vec3(0, 0, 0.04)};
  const RigidMotion g({e}, 100.0);
  EXPECT_NEAR(g.pose(0.5).d.z(), 0.0, 1e-15);
  EXPECT_NEAR(g.pose(3.5).d.z(), 0.04, 1e-12);
  EXPECT_NEAR(g.pose(10.0).d.z(), 0.02, 1e-12);
  EXPECT_TRUE(g.active(4.0));
  EXPECT_FALSE(g.active(7.0));
}

TEST(RigidMotion, RotationIsAboutThePivot) {
  RigidEvent e;
  e.rise_s = 1.0;
  e.rotation_rad = Vec3(0, 0, 0.5 * std::numbers::pi);
  e.pivot_m = Vec3(0.05, 0.05, 0.0);
  const RigidMotion g({e}, 100.0);
  const Rigid r = g.pose(2.0);
  EXPECT_NEAR((r.apply(e.pivot_m) - e.pivot_m).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.apply(Vec3(0.06, 0.05, 0.0)) - Vec3(0.05, 0.06, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.inverse_apply(r.apply(Vec3(0.01, 0.02, 0.03))) - Vec3(0.01, 0.02, 0.03)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace wf::golden
