#pragma once
// Levenberg–Marquardt refinement of a magnet pose on the eq 5.9 residuals, with the analytic Jacobian.
//
// Unit-moment parameterization: the moment stays a unit vector by construction. Around the current
// direction h0 two unit vectors e1, e2 complete an orthonormal basis; the step parameters (u, v) give
//   h(u, v) = (h0 + u e1 + v e2) / |h0 + u e1 + v e2|,
// whose derivative at u = v = 0 is exactly (e1, e2). After every accepted step h0 <- h(u, v) and the
// basis is rebuilt, so the Jacobian is always taken at u = v = 0 and there is no pole or gimbal lock
// (as with spherical angles) and no constraint to enforce. Parameters: (a, b, c, u, v) with known
// strength, plus s = bt / bt_ref when the strength is estimated (bt_ref keeps s near 1).
// Damping: Marquardt's scaled form (J^T J + lambda diag(J^T J)) delta = -J^T r, lambda x0.3 on an
// accepted step and x10 on a rejected one.
#include "golden/algorithms/magnetic/dipole.hpp"
#include "golden/algorithms/magnetic/problem.hpp"
#include "golden/algorithms/magnetic/settings.hpp"

namespace wf::golden::magnetic {

/// Why an LM run stopped.
enum class LmStatus {
  kConverged,        ///< cost or step below tolerance
  kMaxIterations,    ///< iteration budget used up (treated as divergence by the fix policy)
  kNumericalFailure, ///< non-finite cost or singular normal equations
};

/// Outcome of one LM run.
struct LmResult {
  MagnetPose pose;        ///< refined pose (h unit)
  double cost_T2 = 0.0;   ///< final E_L, T^2
  int iterations = 0;     ///< Jacobian evaluations
  LmStatus status = LmStatus::kConverged;
};

/// Refines `start` on `problem`; `estimate_strength` frees bt.
LmResult run_lm(const Problem& problem, const MagnetPose& start, const LmSettings& settings,
                bool estimate_strength);

/// Two unit vectors that, with unit `h`, form a right-handed orthonormal basis (e1, e2, h).
void tangent_basis(const Vec3& h, Vec3* e1, Vec3* e2);

}  // namespace wf::golden::magnetic
