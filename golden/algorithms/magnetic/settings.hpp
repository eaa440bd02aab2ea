#pragma once
// Settings of the host magnetic solver (thesis chapter 5, Fig 5.12). SI units inside (m, T, s); the
// thesis's file units (cm, ms) are converted by `thesis_*` helpers so the loader never scales by hand.
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"
#include "golden/common/records/units.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wf::golden::magnetic {

/// Which sensor pairs form the differential residuals (eq 5.5–5.9).
enum class PairMode {
  kAll,       ///< every pair i<j (the thesis: 36 pairs for 9 sensors)
  kAdjacent,  ///< only pairs at the grid pitch (12 pairs on a 3x3 grid); less sensitive to field gradients
};

/// Most belt sensors PairMode::kAdjacent supports (its cost keeps per-sensor fields on the stack).
inline constexpr std::size_t kMaxAdjacentSensors = 64;

/// Converts OPT_BOUNDS (position in cm, moment unitless) to PsoSettings bounds (m, unitless).
std::array<double, 6> bounds_from_thesis_units(const std::array<double, 6>& cm_and_unitless);

/// Belt geometry: where the magnetometers sit in the belt frame.
struct BeltGeometry {
  std::vector<Vec3> sensor_positions_m;  ///< sensor centres, belt frame, m (Fig 5.12 order)
  double full_scale_T = 1.6e-3;          ///< magnetometer range, T (LIS3MDL +-16 gauss)
};

/// The magnet in the capsule.
struct MagnetSettings {
  double moment_Am2 = MagnetConfig{}.moment_Am2;  ///< dipole moment |m|, A*m^2 (thesis magnet: Br*V/mu0 ~ 1)
  bool estimate_strength = false;  ///< true: |m| is a free parameter of the fit (eq 5.1's M_T unknown)
};

/// Global-best particle swarm (the thesis's PSO_OPTIONS / PSO_PARTICLES / PSO_ITERATION / OPT_BOUNDS).
/// The thesis's values are stated once, in [optimizer] (OptimizerConfig); these defaults are those.
struct PsoSettings {
  double c1 = OptimizerConfig{}.pso_c1;          ///< cognitive coefficient (pull to the particle's best), unitless
  double c2 = OptimizerConfig{}.pso_c2;          ///< social coefficient (pull to the swarm's best), unitless
  double w = OptimizerConfig{}.pso_w;            ///< inertia weight, unitless
  int particles = OptimizerConfig{}.pso_particles;    ///< swarm size
  int iterations = OptimizerConfig{}.pso_iterations;  ///< velocity updates per run
  /// Bounds of (x, y, z, m, n, p): position in m, moment components unitless (OPT_BOUNDS).
  std::array<double, 6> lower = bounds_from_thesis_units(OptimizerConfig{}.bounds_lower);
  std::array<double, 6> upper = bounds_from_thesis_units(OptimizerConfig{}.bounds_upper);
  double init_velocity_fraction = 0.1;  ///< initial |v| per axis as a fraction of the bound span, unitless
  /// Search E_L minimized over the strength (closed form) even when the strength is known: that cost has
  /// no false basins from a wrong distance/strength balance (measured: misses 1 % -> 0 %); the LM polish
  /// then applies the known strength.
  bool profile_strength = true;
};

/// Levenberg–Marquardt refinement and its failure detection.
struct LmSettings {
  int max_iterations = 30;            ///< iterations per fix before giving up (divergence)
  double initial_lambda = 1e-3;       ///< initial damping, relative to diag(J^T J), unitless
  double cost_tolerance = 1e-10;      ///< stop when the relative cost decrease falls below this
  double step_tolerance_m = 1e-9;     ///< stop when the position step falls below this, m
  /// A fix fails when rms(residual) / rms(centred measurement) exceeds this (model does not fit), unitless.
  double max_relative_residual = 0.25;
  double max_jump_m = 0.03;           ///< a fix that moves more than this from the last one fails, m
};

/// When fixes are made (MAX_OPT_CYCLE, OPT_AVG_SAMPLE_NUM, UPDATE_LOC_INTERVAL); defaults from [optimizer].
struct FixPolicy {
  int max_opt_cycle = OptimizerConfig{}.max_opt_cycle;            ///< LM fixes between two PSO runs
  int opt_avg_sample_num = OptimizerConfig{}.opt_avg_sample_num;  ///< belt samples averaged into one fix
  double update_loc_interval_s = OptimizerConfig{}.update_loc_interval_ms * units::kSPerMs;  ///< time between fixes, s
};

/// Detection of broken magnetometers (excluded with a warning, never a crash).
struct HealthSettings {
  int stuck_samples = 25;           ///< bit-identical consecutive readings that mean "stuck"
  double saturation_fraction = 0.995;  ///< |axis| >= this * full scale means "saturated", unitless
  int min_active_sensors = 4;       ///< fewer healthy sensors than this: no fix is made
};

/// Everything the magnetic localizer needs.
struct MagneticSettings {
  BeltGeometry belt;
  MagnetSettings magnet;
  PairMode pairs = PairMode::kAll;
  PsoSettings pso;
  LmSettings lm;
  FixPolicy policy;
  HealthSettings health;
  std::uint64_t seed = 1;  ///< PSO random seed (runs are reproducible)
};

/// The validation table of each settings struct: every value finite and in its range, every lower bound
/// below its upper bound. The file-level table ([optimizer], [magnet], [belt] in
/// golden/common/config/load.cpp) names file, line and key and shares these limits; this one guards
/// settings built in code. Throws std::invalid_argument "magnetic settings: pso.particles = 0: must be finite
/// and in [1, 100000]". The tracker checks its settings once, when it is made; run_pso checks its own.
void check_settings(const BeltGeometry& s);
void check_settings(const MagnetSettings& s);
void check_settings(const PsoSettings& s);
void check_settings(const LmSettings& s);
void check_settings(const FixPolicy& s);
void check_settings(const HealthSettings& s);
/// Every struct of `s`, and the health rule against the belt (min_active_sensors <= sensors).
void check_settings(const MagneticSettings& s);

/// The thesis's belt (Fig 5.12 MAG_SESNOR_COORD, cm), converted to m.
std::vector<Vec3> thesis_sensor_positions_m();

/// Converts a Fig 5.12-style list of [x, y, z] in cm to m.
std::vector<Vec3> sensor_positions_from_cm(const std::vector<std::array<double, 3>>& cm);

/// Settings with every thesis default (Fig 5.12), belt included.
MagneticSettings thesis_magnetic_settings();

/// B_T = mu0 * |m| / (4 pi): the dipole constant of eq 5.1, T*m^3.
double dipole_constant_Tm3(double moment_Am2);

}  // namespace wf::golden::magnetic
