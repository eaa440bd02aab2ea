#pragma once
// Point-dipole field of the capsule magnet at one sensor (thesis eq 5.1–5.3) and its analytic Jacobian.
// Inline: the PSO evaluates it 9 x 22 500 times per run.
#include "golden/common/records/samples.hpp"

#include <Eigen/Core>

#include <cmath>

namespace wf::golden::magnetic {

/// Magnet state the solver estimates: position, unit moment direction and dipole constant.
struct MagnetPose {
  Vec3 p_m = Vec3::Zero();        ///< magnet centre, belt frame, m  ([a, b, c] of eq 5.2)
  Vec3 h = Vec3::UnitZ();         ///< moment direction, unit ([m, n, p] of eq 5.2)
  double bt_Tm3 = 1e-7;           ///< B_T = mu_r mu0 M_T / (4 pi) of eq 5.1, T*m^3
};

/// The same field with a positive dipole constant: eq 5.3 is linear in bt h, so (-bt, h) and (bt, -h) are
/// one magnet; solvers report the positive form.
inline MagnetPose with_positive_strength(MagnetPose pose) {
  if (pose.bt_Tm3 < 0.0) {
    pose.bt_Tm3 = -pose.bt_Tm3;
    pose.h = -pose.h;
  }
  return pose;
}

/// Field of the dipole at `sensor_m` (eq 5.3), T. `h` must be unit; bt in T*m^3.
inline Vec3 dipole_field(const Vec3& sensor_m, const Vec3& magnet_m, const Vec3& h, double bt_Tm3) {
  const Vec3 P = sensor_m - magnet_m;  // eq 5.2: from the magnet to the sensor
  const double r2 = P.squaredNorm();
  const double inv_r = 1.0 / std::sqrt(r2);
  const double inv_r3 = inv_r * inv_r * inv_r;
  const double inv_r5 = inv_r3 * inv_r * inv_r;
  return bt_Tm3 * (3.0 * h.dot(P) * inv_r5 * P - inv_r3 * h);
}

/// Field and its partial derivatives at one sensor: d/d(magnet position) and d/d(h) (h treated as free).
struct DipoleJacobian {
  Vec3 b_T;                   ///< field, T
  Eigen::Matrix3d d_pos;      ///< dB/d(magnet position), T/m
  Eigen::Matrix3d d_h;        ///< dB/dh, T (per unit of h)
};

/// Field plus analytic Jacobian (derivatives of eq 5.3).
///   dB/dP = bt [3 (P h^T + h P^T + (h.P) I) / r^5 - 15 (h.P) P P^T / r^7],  dB/da = -dB/dP
///   dB/dh = bt [3 P P^T / r^5 - I / r^3]
inline DipoleJacobian dipole_field_jacobian(const Vec3& sensor_m, const Vec3& magnet_m, const Vec3& h,
                                            double bt_Tm3) {
  const Vec3 P = sensor_m - magnet_m;
  const double r2 = P.squaredNorm();
  const double inv_r = 1.0 / std::sqrt(r2);
  const double inv_r2 = inv_r * inv_r;
  const double inv_r3 = inv_r2 * inv_r;
  const double inv_r5 = inv_r3 * inv_r2;
  const double hp = h.dot(P);
  DipoleJacobian j;
  j.b_T = bt_Tm3 * (3.0 * hp * inv_r5 * P - inv_r3 * h);
  const Eigen::Matrix3d ppt = P * P.transpose();
  const Eigen::Matrix3d dB_dP =
      bt_Tm3 * (3.0 * inv_r5 * (P * h.transpose() + h * P.transpose() + hp * Eigen::Matrix3d::Identity()) -
                15.0 * hp * inv_r5 * inv_r2 * ppt);
  j.d_pos = -dB_dP;
  j.d_h = bt_Tm3 * (3.0 * inv_r5 * ppt - inv_r3 * Eigen::Matrix3d::Identity());
  return j;
}

}  // namespace wf::golden::magnetic
