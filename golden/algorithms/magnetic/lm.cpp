#include "golden/algorithms/magnetic/lm.hpp"

#include <Eigen/Cholesky>

#include <cmath>

namespace wf::golden::magnetic {

namespace {
constexpr double kLambdaDown = 0.3;   // damping factor after an accepted step
constexpr double kLambdaUp = 10.0;    // damping factor after a rejected step
constexpr double kLambdaMax = 1e12;   // beyond this the step is zero in practice: stop
constexpr double kDiagFloor = 1e-30;  // keeps diag(J^T J) positive for an unobservable parameter
constexpr int kMaxParams = 6;
constexpr double kExactFitFraction = 1e-26;  // cost this far below the signal: an exact fit, stop

using ParamVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParams, 1>;
using NormalMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxParams, kMaxParams>;

MagnetPose apply_step(const MagnetPose& p, const ParamVec& delta, const Vec3& e1, const Vec3& e2, double bt_ref,
                      bool estimate) {
  MagnetPose q = p;
  q.p_m += delta.head<3>();
  q.h = (p.h + delta(3) * e1 + delta(4) * e2).normalized();
  if (estimate) q.bt_Tm3 = p.bt_Tm3 + delta(5) * bt_ref;
  return q;
}
}  // namespace

void tangent_basis(const Vec3& h, Vec3* e1, Vec3* e2) {
  // Cross with the world axis least aligned with h: well conditioned for every h.
  const Vec3 a = std::abs(h.x()) < 0.6 ? Vec3::UnitX() : (std::abs(h.y()) < 0.6 ? Vec3::UnitY() : Vec3::UnitZ());
  *e1 = h.cross(a).normalized();
  *e2 = h.cross(*e1);
}

LmResult run_lm(const Problem& problem, const MagnetPose& start, const LmSettings& s, bool estimate) {
  const int np = estimate ? 6 : 5;
  const double bt_ref = start.bt_Tm3 != 0.0 ? std::abs(start.bt_Tm3) : 1e-7;
  LmResult out;
  out.pose = start;
  out.pose.h = start.h.normalized();
  ResidualJacobian rj;
  problem.residuals(out.pose, &rj, true);
  double cost = rj.r.squaredNorm();
  if (!std::isfinite(cost)) {
    out.status = LmStatus::kNumericalFailure;
    out.cost_T2 = cost;
    return out;
  }
  double lambda = s.initial_lambda;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, Eigen::Dynamic, kMaxParams> J(rj.r.size(), np);
  ResidualJacobian trial;
  out.status = LmStatus::kMaxIterations;
  int it = 0;
  bool need_jacobian = false;
  Vec3 e1, e2;
  tangent_basis(out.pose.h, &e1, &e2);
  for (; it < s.max_iterations; ++it) {
    if (need_jacobian) {
      problem.residuals(out.pose, &rj, true);
      tangent_basis(out.pose.h, &e1, &e2);
      need_jacobian = false;
    }
    // Reduced Jacobian: position columns, h columns projected on (e1, e2), scaled bt column.
    J.leftCols<3>() = rj.J.leftCols<3>();
    J.col(3) = rj.J.middleCols<3>(3) * e1;
    J.col(4) = rj.J.middleCols<3>(3) * e2;
    if (estimate) J.col(5) = rj.J.col(6) * bt_ref;
    const NormalMat JtJ = J.transpose() * J;
    const ParamVec g = J.transpose() * rj.r;
    bool accepted = false;
    while (lambda < kLambdaMax) {
      NormalMat A = JtJ;
      for (int k = 0; k < np; ++k) A(k, k) += lambda * std::max(JtJ(k, k), kDiagFloor);
      const Eigen::LDLT<NormalMat> ldlt(A);
      if (ldlt.info() != Eigen::Success) {
        lambda *= kLambdaUp;
        continue;
      }
      const ParamVec delta = -ldlt.solve(g);
      if (!delta.allFinite()) {
        lambda *= kLambdaUp;
        continue;
      }
      const MagnetPose cand = apply_step(out.pose, delta, e1, e2, bt_ref, estimate);
      problem.residuals(cand, &trial, false);
      const double c = trial.r.squaredNorm();
      if (std::isfinite(c) && c < cost) {
        const double decrease = (cost - c) / std::max(cost, kDiagFloor);
        out.pose = cand;
        cost = c;
        lambda *= kLambdaDown;
        accepted = true;
        need_jacobian = true;
        if (decrease < s.cost_tolerance || delta.head<3>().norm() < s.step_tolerance_m ||
            cost <= kExactFitFraction * problem.measurement_cost()) {
          out.status = LmStatus::kConverged;
        }
        break;
      }
      lambda *= kLambdaUp;
    }
    if (!accepted) {
      // No step lowers the cost: we are at a (local) minimum to machine precision.
      out.status = LmStatus::kConverged;
      ++it;
      break;
    }
    if (out.status == LmStatus::kConverged) {
      ++it;
      break;
    }
  }
  out.pose = with_positive_strength(out.pose);
  out.cost_T2 = cost;
  out.iterations = it;
  return out;
}

}  // namespace wf::golden::magnetic
