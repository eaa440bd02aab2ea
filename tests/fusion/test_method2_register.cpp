// Method 2's localizers through the registry, with the thesis configuration (golden/common/config/thesis.toml).
#include "golden/common/config/load.hpp"
#include "golden/algorithms/fusion/register.hpp"
#include "golden/algorithms/localize/registry.hpp"
#include "golden/algorithms/magnetic/dipole.hpp"
#include "golden/algorithms/magnetic/settings.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wf::golden {
namespace {

TEST(Method2Register, ConfigMapsToSettings) {
  const Config c = default_config();
  const fusion::Method2Settings s = method2_settings_from(c);
  ASSERT_EQ(s.magnetic.belt.sensor_positions_m.size(), 9u);
  EXPECT_NEAR(s.magnetic.belt.sensor_positions_m[0].x(), 0.10, 1e-12);  // Fig 5.12: sensor 0 at (10, 10, 0) cm
  EXPECT_NEAR(s.magnetic.pso.lower[0], -0.03, 1e-12);
  EXPECT_NEAR(s.magnetic.pso.upper[2], 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(s.magnetic.pso.upper[3], 1.0);
  EXPECT_NEAR(s.magnetic.policy.update_loc_interval_s, 0.1, 1e-12);
  EXPECT_EQ(s.magnetic.policy.max_opt_cycle, 50);
  EXPECT_EQ(s.magnetic.policy.opt_avg_sample_num, 5);
  EXPECT_DOUBLE_EQ(s.fusion.alpha_min, 0.01);
  EXPECT_DOUBLE_EQ(s.fusion.alpha_max, 0.1);
  EXPECT_DOUBLE_EQ(s.fusion.disp_alpha_max, 70.0);
  EXPECT_DOUBLE_EQ(s.fusion.dx_coef_cm, 0.0035);
}

TEST(Method2Register, MethodsRunFromTheRegistry) {
  register_method2_localizers();
  RunData run;
  const auto sensors = magnetic::thesis_sensor_positions_m();
  const Vec3 p(0.05, 0.04, 0.07), h = Vec3(1, 0.1, 0).normalized();
  for (int k = 0; k < 100; ++k) {
    BeltSample b;
    b.t_s = k * 0.02;
    for (const auto& s : sensors) b.b_T.push_back(magnetic::dipole_field(s, p, h, 1e-7) + Vec3(20e-6, 0, -40e-6));
    b.cameras = {CameraReport{0, 0, 255}};
    run.belt.push_back(b);
  }
  const Config c = default_config();
  LocalizeOptions o;
  o.quiet = true;
  for (const char* m : {"magnetic", "magnetofuse", "odometry-mag"}) {
    const LocalizerEntry* e = find_localizer(m, "float");
    ASSERT_NE(e, nullptr) << m;
    const auto track = e->fn(run, c, o);
    ASSERT_FALSE(track.empty()) << m;
    EXPECT_LT((track.back().p_m - p).norm(), 1e-4) << m;
    EXPECT_EQ(std::isnan(track.back().alpha), std::string(m) != "magnetofuse") << m;
  }
}

}  // namespace
}  // namespace wf::golden
