// Finite-cylinder field after Derby & Olbert, "Cylindrical magnets and ideal solenoids",
// Am. J. Phys. 78, 229 (2010), eqs. for B_rho and B_z in terms of Bulirsch's cel.
#include "golden/testbed/magnet_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wf::golden {
namespace {
constexpr double kCelTolerance = 1e-13;  // relative; the iteration converges quadratically
constexpr double kTinyKc = 1e-300;       // kc = 0 only exactly on the rim edge (field is singular there)
constexpr int kCelMaxIterations = 64;
}  // namespace

double CylinderMagnet::moment_Am2() const {
  const double radius = 0.5 * diameter_m;
  return remanence_T * std::numbers::pi * radius * radius * length_m / kMu0;
}

double bulirsch_cel(double kc, double p, double a, double b) {
  // Bulirsch (1969), as given in Numerical Recipes §6.11 (algorithm, not code).
  double qc = std::max(std::abs(kc), kTinyKc);
  double e = qc;
  double em = 1.0;
  if (p > 0.0) {
    p = std::sqrt(p);
    b /= p;
  } else {
    double f = qc * qc;
    double q = 1.0 - f;
    const double g = 1.0 - p;
    f -= p;
    q *= (b - a * p);
    p = std::sqrt(f / g);
    a = (a - b) / g;
    b = -q / (g * g * p) + a * p;
  }
  for (int i = 0; i < kCelMaxIterations; ++i) {
    const double f = a;
    a += b / p;
    double g = e / p;
    b += f * g;
    b += b;
    p += g;
    g = em;
    em += qc;
    if (std::abs(g - qc) <= g * kCelTolerance) break;
    qc = std::sqrt(e);
    qc += qc;
    e = qc * em;
  }
  return 0.5 * std::numbers::pi * (b + a * em) / (em * (em + p));
}

Vec3 cylinder_field(const CylinderMagnet& magnet, const Vec3& axis, const Vec3& r) {
  const double a = 0.5 * magnet.diameter_m;   // radius
  const double hb = 0.5 * magnet.length_m;    // half length
  const double z = r.dot(axis);
  const Vec3 radial = r - z * axis;
  const double rho = radial.norm();
  // B0 = mu0 M / pi with magnetization M = Br / mu0.
  const double b0 = magnet.remanence_T / std::numbers::pi;
  const double zp = z + hb;
  const double zm = z - hb;
  const double sum2 = (rho + a) * (rho + a);
  const double dif2 = (a - rho) * (a - rho);
  const double np = std::sqrt(zp * zp + sum2);
  const double nm = std::sqrt(zm * zm + sum2);
  const double alpha_p = a / np;
  const double alpha_m = a / nm;
  const double beta_p = zp / np;
  const double beta_m = zm / nm;
  const double gamma = (a - rho) / (a + rho);
  const double kp = std::sqrt((zp * zp + dif2) / (zp * zp + sum2));
  const double km = std::sqrt((zm * zm + dif2) / (zm * zm + sum2));
  const double b_rho = b0 * (alpha_p * bulirsch_cel(kp, 1.0, 1.0, -1.0) - alpha_m * bulirsch_cel(km, 1.0, 1.0, -1.0));
  const double b_z = b0 * a / (a + rho) *
                     (beta_p * bulirsch_cel(kp, gamma * gamma, 1.0, gamma) -
                      beta_m * bulirsch_cel(km, gamma * gamma, 1.0, gamma));
  Vec3 out = b_z * axis;
  if (rho > 0.0) out += (b_rho / rho) * radial;
  return out;
}

Vec3 dipole_field(const Vec3& m, const Vec3& r) {
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  const double k = kMu0 / (4.0 * std::numbers::pi);
  return k * (3.0 * m.dot(r) * r / (r2 * r2 * rn) - m / (r2 * rn));
}

double cylinder_on_axis_field(const CylinderMagnet& magnet, double z) {
  const double a = 0.5 * magnet.diameter_m;
  const double hb = 0.5 * magnet.length_m;
  const double zp = z + hb;
  const double zm = z - hb;
  return 0.5 * magnet.remanence_T * (zp / std::sqrt(zp * zp + a * a) - zm / std::sqrt(zm * zm + a * a));
}

}  // namespace wf::golden
