#pragma once
// Magnetic field of the capsule magnet: the exact field of a uniformly axially magnetized finite
// cylinder (Derby & Olbert 2010, with Bulirsch's generalized complete elliptic integral), and the point
// dipole of thesis eq 5.1 for comparison. SI units: m, T, A*m^2.
#include "golden/common/records/samples.hpp"

namespace wf::golden {

/// A cylindrical permanent magnet magnetized along its axis.
struct CylinderMagnet {
  double diameter_m = 0.010;   ///< thesis §5.3: NdFeB 10 mm x 12 mm
  double length_m = 0.012;
  double remanence_T = 1.3;    ///< Br of sintered NdFeB (N35..N42: 1.17..1.32 T)
  /// Magnetic moment, A*m^2: m = Br V / mu0 (≈ 0.98 A*m^2 for the defaults).
  double moment_Am2() const;
};

/// Vacuum permeability, T*m/A.
inline constexpr double kMu0 = 1.25663706212e-6;

/// Bulirsch's generalized complete elliptic integral cel(kc, p, a, b)
/// = int_0^{pi/2} (a cos^2 + b sin^2) / ((cos^2 + p sin^2) sqrt(cos^2 + kc^2 sin^2)) dphi.
double bulirsch_cel(double kc, double p, double a, double b);

/// Exact field of `magnet` centred at the origin with unit axis `axis`, at point r (m); T.
Vec3 cylinder_field(const CylinderMagnet& magnet, const Vec3& axis, const Vec3& r);

/// Point-dipole field (thesis eq 5.1) of moment m (A*m^2) at the origin, at point r (m); T.
Vec3 dipole_field(const Vec3& moment_Am2, const Vec3& r);

/// Closed-form on-axis field of the cylinder at distance z (m) from its centre along the axis; T.
double cylinder_on_axis_field(const CylinderMagnet& magnet, double z);

}  // namespace wf::golden
