#include "golden/algorithms/magnetic/pso.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace wf::golden::magnetic {

namespace {
constexpr int kDims = 6;
constexpr double kMinMomentNorm = 1e-9;  // a (m, n, p) shorter than this has no direction

using State = std::array<double, kDims>;

// E_L of one candidate; the moment part is normalized first (eq 5.2's constraint).
double evaluate(const Problem& problem, const State& x, bool estimate, double bt, double* bt_out) {
  const Vec3 mom(x[3], x[4], x[5]);
  const double norm = mom.norm();
  if (!(norm > kMinMomentNorm)) return std::numeric_limits<double>::infinity();
  const Vec3 h = mom / norm;
  const Vec3 p(x[0], x[1], x[2]);
  if (estimate) return problem.cost_profiled(p, h, bt_out);
  *bt_out = bt;
  return problem.cost(p, h, bt);
}
}  // namespace

PsoResult run_pso(const Problem& problem, const PsoSettings& s, bool estimate_strength, double bt_Tm3,
                  std::uint64_t seed) {
  check_settings(s);  // the validation table of PsoSettings (settings.hpp)
  SplitMix64 rng(seed);
  const auto np = static_cast<std::size_t>(s.particles);
  std::vector<State> x(np), v(np), pbest(np);
  std::vector<double> pbest_cost(np), pbest_bt(np);
  State gbest{};
  double gbest_cost = std::numeric_limits<double>::infinity();
  double gbest_bt = bt_Tm3;
  int evals = 0;

  for (std::size_t i = 0; i < np; ++i) {
    for (std::size_t d = 0; d < kDims; ++d) {
      const double span = s.upper[d] - s.lower[d];
      x[i][d] = s.lower[d] + span * rng.uniform();
      v[i][d] = s.init_velocity_fraction * span * (2.0 * rng.uniform() - 1.0);
    }
    double bt = bt_Tm3;
    const double c = evaluate(problem, x[i], estimate_strength, bt_Tm3, &bt);
    ++evals;
    pbest[i] = x[i];
    pbest_cost[i] = c;
    pbest_bt[i] = bt;
    if (c < gbest_cost) {
      gbest_cost = c;
      gbest = x[i];
      gbest_bt = bt;
    }
  }
  if (!std::isfinite(gbest_cost)) gbest = x[0];

  for (int it = 0; it < s.iterations; ++it) {
    // Synchronous update: every particle sees the gbest of the previous iteration.
    const State g = gbest;
    for (std::size_t i = 0; i < np; ++i) {
      for (std::size_t d = 0; d < kDims; ++d) {
        const double r1 = rng.uniform(), r2 = rng.uniform();
        double vd = s.w * v[i][d] + s.c1 * r1 * (pbest[i][d] - x[i][d]) + s.c2 * r2 * (g[d] - x[i][d]);
        double xd = x[i][d] + vd;
        if (xd < s.lower[d]) {
          xd = s.lower[d];
          vd = 0.0;
        } else if (xd > s.upper[d]) {
          xd = s.upper[d];
          vd = 0.0;
        }
        x[i][d] = xd;
        v[i][d] = vd;
      }
      double bt = bt_Tm3;
      const double c = evaluate(problem, x[i], estimate_strength, bt_Tm3, &bt);
      ++evals;
      if (c < pbest_cost[i]) {
        pbest_cost[i] = c;
        pbest[i] = x[i];
        pbest_bt[i] = bt;
        if (c < gbest_cost) {
          gbest_cost = c;
          gbest = x[i];
          gbest_bt = bt;
        }
      }
    }
  }

  PsoResult out;
  const Vec3 mom(gbest[3], gbest[4], gbest[5]);
  out.pose.p_m = Vec3(gbest[0], gbest[1], gbest[2]);
  out.pose.h = mom.norm() > kMinMomentNorm ? Vec3(mom.normalized()) : Vec3(Vec3::UnitZ());
  out.pose.bt_Tm3 = gbest_bt;
  out.pose = with_positive_strength(out.pose);  // profiled strength may come out negative
  out.cost_T2 = gbest_cost;
  out.evaluations = evals;
  return out;
}

}  // namespace wf::golden::magnetic
