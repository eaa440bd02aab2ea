// Method 2 in the localizer registry.
#include "golden/algorithms/fusion/register.hpp"

#include "golden/algorithms/localize/registry.hpp"
#include "golden/algorithms/method1/calibration.hpp"
#include "golden/algorithms/magnetic/settings.hpp"
#include "golden/common/records/units.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace wf::golden {

namespace {
constexpr std::size_t kMaxPrintedWarnings = 20;  // the rest are counted, not printed

std::vector<TrackSample> run(const RunData& data, const Config& config, const LocalizeOptions& options,
                             fusion::Method2 method) {
  const fusion::Method2Settings s = method2_settings_from(config);
  std::vector<std::string> warnings;
  const std::vector<BeltSample> belt = method1::calibrated_belt(data.belt, config.calibration);
  auto track = fusion::localize_method2(belt, s, method, &warnings);
  if (!options.quiet) {
    for (std::size_t i = 0; i < warnings.size() && i < kMaxPrintedWarnings; ++i)
      std::fprintf(stderr, "wcefuse: warning: %s\n", warnings[i].c_str());
    if (warnings.size() > kMaxPrintedWarnings)
      std::fprintf(stderr, "wcefuse: warning: %zu more warnings not shown\n", warnings.size() - kMaxPrintedWarnings);
  }
  return track;
}
}  // namespace

fusion::Method2Settings method2_settings_from(const Config& c) {
  fusion::Method2Settings s;
  auto& m = s.magnetic;
  m.belt.sensor_positions_m = magnetic::sensor_positions_from_cm(c.belt.sensor_positions_cm);
  m.magnet.moment_Am2 = c.magnet.moment_Am2;
  m.pso.c1 = c.optimizer.pso_c1;
  m.pso.c2 = c.optimizer.pso_c2;
  m.pso.w = c.optimizer.pso_w;
  m.pso.particles = c.optimizer.pso_particles;
  m.pso.iterations = c.optimizer.pso_iterations;
  m.pso.lower = magnetic::bounds_from_thesis_units(c.optimizer.bounds_lower);
  m.pso.upper = magnetic::bounds_from_thesis_units(c.optimizer.bounds_upper);
  m.policy.max_opt_cycle = c.optimizer.max_opt_cycle;
  m.policy.opt_avg_sample_num = c.optimizer.opt_avg_sample_num;
  m.policy.update_loc_interval_s = c.optimizer.update_loc_interval_ms * units::kSPerMs;
  s.fusion.alpha_min = c.fusion.alpha_min;
  s.fusion.alpha_max = c.fusion.alpha_max;
  s.fusion.disp_alpha_max = c.fusion.disp_alpha_max;
  s.fusion.dx_coef_cm = c.fusion.dx_coef;
  s.fusion.min_squal = c.odometry.min_squal;
  return s;
}

void register_method2_localizers() {
  register_localizer(
      "magnetic", "float",
      [](const RunData& d, const Config& c, const LocalizeOptions& o) { return run(d, c, o, fusion::Method2::kMagnetic); },
      "Method 2, magnet only: PSO + Levenberg-Marquardt on the belt's pairwise field differences (eq 5.1-5.9)");
  register_localizer(
      "magnetofuse", "float",
      [](const RunData& d, const Config& c, const LocalizeOptions& o) { return run(d, c, o, fusion::Method2::kMagnetOFuse); },
      "Method 2, MagnetOFuse: magnetic fixes fused with camera odometry along the moment, dynamic alpha");
  register_localizer(
      "odometry-mag", "float",
      [](const RunData& d, const Config& c, const LocalizeOptions& o) { return run(d, c, o, fusion::Method2::kOdometryMag); },
      "Method 2, odometry only: camera displacement along the magnetic moment (eq 5.11, 5.12), no fusion");
}

}  // namespace wf::golden
