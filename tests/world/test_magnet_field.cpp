// The finite-cylinder field: against the dipole far away, the closed-form on-axis field, and a direct
// numerical Biot-Savart integration of the magnet's surface current near the magnet.
#include "golden/testbed/magnet_field.hpp"
#include "golden/testbed/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wf::golden {
namespace {

TEST(MagnetField, MomentOfThesisMagnetIsAboutOneAm2) {
  const CylinderMagnet m;
  EXPECT_NEAR(m.moment_Am2(), 0.975, 0.01);
}

TEST(MagnetField, MatchesDipoleBeyondTenMagnetLengths) {
  const CylinderMagnet m;
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const Vec3 axis = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
    const Vec3 dir = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
    const double dist = rng.uniform(10.0, 30.0) * m.length_m;
    const Vec3 r = dist * dir;
    const Vec3 exact = cylinder_field(m, axis, r);
    const Vec3 dip = dipole_field(m.moment_Am2() * axis, r);
    EXPECT_LT((exact - dip).norm() / dip.norm(), 0.01) << "distance " << dist;
  }
}

TEST(MagnetField, DiffersFromDipoleNearTheMagnet) {
  const CylinderMagnet m;
  const Vec3 r(0.0, 0.0, 0.015);
  const Vec3 exact = cylinder_field(m, Vec3::UnitZ(), r);
  const Vec3 dip = dipole_field(m.moment_Am2() * Vec3::UnitZ(), r);
  EXPECT_GT((exact - dip).norm() / dip.norm(), 0.05);
}

TEST(MagnetField, OnAxisMatchesClosedForm) {
  const CylinderMagnet m;
  for (const double z : {-0.2, -0.03, -0.0061, 0.0, 0.003, 0.0061, 0.008, 0.02, 0.1}) {
    const Vec3 b = cylinder_field(m, Vec3::UnitZ(), Vec3(0.0, 0.0, z));
    const double ref = cylinder_on_axis_field(m, z);
    EXPECT_NEAR(b.z(), ref, 1e-10 * std::abs(ref) + 1e-15) << "z " << z;
    EXPECT_NEAR(b.x(), 0.0, 1e-15);
    EXPECT_NEAR(b.y(), 0.0, 1e-15);
  }
}

/// Field of the surface current K = M (A/m) on the side of the cylinder, by midpoint Biot-Savart sums.
Vec3 biot_savart_cylinder(const CylinderMagnet& m, const Vec3& p, int nz, int nphi) {
  const double a = 0.5 * m.diameter_m;
  const double magnetization = m.remanence_T / kMu0;
  const double dz = m.length_m / nz;
  const double dphi = 2.0 * std::numbers::pi / nphi;
  Vec3 b = Vec3::Zero();
  for (int i = 0; i < nz; ++i) {
    const double z = -0.5 * m.length_m + (i + 0.5) * dz;
    for (int j = 0; j < nphi; ++j) {
      const double phi = (j + 0.5) * dphi;
      const Vec3 src(a * std::cos(phi), a * std::sin(phi), z);
      const Vec3 dl = Vec3(-std::sin(phi), std::cos(phi), 0.0) * (a * dphi);
      const Vec3 r = p - src;
      const double rn = r.norm();
      b += (kMu0 / (4.0 * std::numbers::pi)) * magnetization * dz * dl.cross(r) / (rn * rn * rn);
    }
  }
  return b;
}

TEST(MagnetField, MatchesNumericalIntegrationNearTheMagnet) {
  const CylinderMagnet m;
  for (const Vec3& p : {Vec3(0.008, 0.0, 0.003), Vec3(0.004, 0.003, 0.009), Vec3(0.012, -0.005, -0.004),
                        Vec3(0.0, 0.002, 0.0075)}) {
    const Vec3 exact = cylinder_field(m, Vec3::UnitZ(), p);
    const Vec3 num = biot_savart_cylinder(m, p, 400, 720);
    EXPECT_LT((exact - num).norm() / num.norm(), 2e-3) << p.transpose();
  }
}

TEST(MagnetField, FollowsTheAxisDirection) {
  const CylinderMagnet m;
  const Vec3 axis = Vec3(1.0, 2.0, -0.5).normalized();
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis).toRotationMatrix();
  const Vec3 p(0.02, -0.01, 0.03);
  const Vec3 b_rot = cylinder_field(m, axis, R * p);
  const Vec3 b_ref = R * cylinder_field(m, Vec3::UnitZ(), p);
  EXPECT_LT((b_rot - b_ref).norm(), 1e-12 * b_ref.norm());
}

}  // namespace
}  // namespace wf::golden
