#include "golden/algorithms/magnetic/settings.hpp"

#include "golden/common/config/config.hpp"
#include "golden/common/records/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>

namespace wf::golden::magnetic {

namespace {
constexpr double kMu0Over4Pi = 1e-7;  // T*m/A, exact enough for the dipole constant (mu0 = 4 pi 1e-7)
constexpr double kUnbounded = std::numeric_limits<double>::max();  // a range with no upper limit (finite still)
constexpr double kPositive = std::numeric_limits<double>::min();   // as a lower limit: "> 0"
constexpr double kMinBeltSensors = 2.0;  // pairwise differences need two sensors
constexpr double kMaxFullScaleT = 1.0;   // far above any magnetometer's range, T
constexpr int kMaxLmIterations = 10000;  // per fix
constexpr double kMaxIntervalS = 1000.0; // between fixes, s (the file's limit: 1e6 ms)
constexpr double kMaxJumpM = 10.0;       // between two fixes, m
constexpr int kMaxStuckSamples = 1000000;

/// One row of a validation table: a named value and its closed range.
struct Rule {
  const char* name;
  double value;
  double lo;
  double hi;
};

/// Throws std::invalid_argument for the first rule whose value is not finite or outside its range.
void check_rules(std::initializer_list<Rule> rules) {
  for (const Rule& r : rules) {
    if (!std::isfinite(r.value) || r.value < r.lo || r.value > r.hi) {
      const std::string lo = r.lo == kPositive ? "(0" : fmt::format("[{}", r.lo);
      const std::string hi = r.hi == kUnbounded ? "inf)" : fmt::format("{}]", r.hi);
      throw std::invalid_argument(fmt::format("magnetic settings: {} = {}: must be finite and in {}, {}", r.name, r.value, lo, hi));
    }
  }
}
}  // namespace

void check_settings(const BeltGeometry& s) {
  check_rules({{"belt.sensors", static_cast<double>(s.sensor_positions_m.size()), kMinBeltSensors,
                static_cast<double>(config_limits::kMaxBeltSensors)},
               {"belt.full_scale_T", s.full_scale_T, kPositive, kMaxFullScaleT}});
  const double max_m = config_limits::kMaxBoundCm * units::kMPerCm;
  for (const Vec3& p : s.sensor_positions_m)
    for (int a = 0; a < 3; ++a) check_rules({{"belt.sensor_positions_m", p(a), -max_m, max_m}});
}

void check_settings(const MagnetSettings& s) {
  check_rules({{"magnet.moment_Am2", s.moment_Am2, kPositive, config_limits::kMaxMomentAm2}});
}

void check_settings(const PsoSettings& s) {
  check_rules({{"pso.c1", s.c1, 0.0, config_limits::kMaxPsoCoefficient},
               {"pso.c2", s.c2, 0.0, config_limits::kMaxPsoCoefficient},
               {"pso.w", s.w, 0.0, config_limits::kMaxPsoInertia},
               {"pso.particles", static_cast<double>(s.particles), 1.0, config_limits::kMaxPsoParticles},
               {"pso.iterations", static_cast<double>(s.iterations), 0.0, config_limits::kMaxPsoIterations},
               {"pso.init_velocity_fraction", s.init_velocity_fraction, 0.0, 1.0}});
  const double max_m = config_limits::kMaxBoundCm * units::kMPerCm;
  for (std::size_t d = 0; d < s.lower.size(); ++d) {
    const double lim = d < 3 ? max_m : 1.0;  // position in m; moment components unitless
    check_rules({{"pso.lower", s.lower[d], -lim, lim}, {"pso.upper", s.upper[d], -lim, lim}});
    if (!(s.lower[d] < s.upper[d]))
      throw std::invalid_argument(fmt::format("magnetic settings: pso.lower[{}] = {} must be < pso.upper[{}] = {}", d,
                                              s.lower[d], d, s.upper[d]));
  }
}

void check_settings(const LmSettings& s) {
  check_rules({{"lm.max_iterations", static_cast<double>(s.max_iterations), 1.0, kMaxLmIterations},
               {"lm.initial_lambda", s.initial_lambda, kPositive, kUnbounded},
               {"lm.cost_tolerance", s.cost_tolerance, 0.0, 1.0},
               {"lm.step_tolerance_m", s.step_tolerance_m, 0.0, kMaxJumpM},
               {"lm.max_relative_residual", s.max_relative_residual, kPositive, kUnbounded},
               {"lm.max_jump_m", s.max_jump_m, kPositive, kMaxJumpM}});
}

void check_settings(const FixPolicy& s) {
  check_rules({{"policy.max_opt_cycle", static_cast<double>(s.max_opt_cycle), 1.0, config_limits::kMaxCycle},
               {"policy.opt_avg_sample_num", static_cast<double>(s.opt_avg_sample_num), 1.0, config_limits::kMaxAveraged},
               {"policy.update_loc_interval_s", s.update_loc_interval_s, kPositive, kMaxIntervalS}});
}

void check_settings(const HealthSettings& s) {
  check_rules({{"health.stuck_samples", static_cast<double>(s.stuck_samples), 1.0, kMaxStuckSamples},
               {"health.saturation_fraction", s.saturation_fraction, kPositive, 1.0},
               {"health.min_active_sensors", static_cast<double>(s.min_active_sensors), kMinBeltSensors,
                static_cast<double>(config_limits::kMaxBeltSensors)}});
}

void check_settings(const MagneticSettings& s) {
  check_settings(s.belt);
  check_settings(s.magnet);
  check_settings(s.pso);
  check_settings(s.lm);
  check_settings(s.policy);
  check_settings(s.health);
  if (s.pairs == PairMode::kAdjacent && s.belt.sensor_positions_m.size() > kMaxAdjacentSensors)
    throw std::invalid_argument(fmt::format("magnetic settings: pairs = adjacent supports at most {} belt sensors, not {}",
                                            kMaxAdjacentSensors, s.belt.sensor_positions_m.size()));
  if (static_cast<std::size_t>(s.health.min_active_sensors) > s.belt.sensor_positions_m.size())
    throw std::invalid_argument(fmt::format("magnetic settings: health.min_active_sensors = {} is more than the belt's {} "
                                            "sensors: no fix could ever be made",
                                            s.health.min_active_sensors, s.belt.sensor_positions_m.size()));
}

std::vector<Vec3> sensor_positions_from_cm(const std::vector<std::array<double, 3>>& cm) {
  std::vector<Vec3> out;
  out.reserve(cm.size());
  for (const auto& p : cm) out.emplace_back(p[0] * units::kMPerCm, p[1] * units::kMPerCm, p[2] * units::kMPerCm);
  return out;
}

std::vector<Vec3> thesis_sensor_positions_m() {
  return sensor_positions_from_cm(BeltConfig{}.sensor_positions_cm);  // the one statement of Fig 5.12's belt
}

std::array<double, 6> bounds_from_thesis_units(const std::array<double, 6>& cm_and_unitless) {
  std::array<double, 6> out = cm_and_unitless;
  for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)] *= units::kMPerCm;
  return out;
}

MagneticSettings thesis_magnetic_settings() {
  MagneticSettings s;
  s.belt.sensor_positions_m = thesis_sensor_positions_m();
  return s;
}

double dipole_constant_Tm3(double moment_Am2) { return kMu0Over4Pi * moment_Am2; }

}  // namespace wf::golden::magnetic
