// Fixed-point chip vs float golden over the 8-hour exam (label slow): every chip method meets the
// added-error goals over 1.44 M samples and no sticky status bit is set (docs/precision.md).
#include "golden/common/config/load.hpp"
#include "host/chip_driver/precision.hpp"
#include "host/chip_driver/sim_run.hpp"

#include <gtest/gtest.h>

namespace wf::host {
namespace {

TEST(FixedVsFloatExam, EightHourExamMeetsTheGoals) {
  const SimulatedRun sim = simulate_file("golden/scenarios/exam_8h.toml");
  const ScenarioPrecision p = measure_precision(sim.run, golden::default_config(), sim.has_magnet, 0);
  ASSERT_FALSE(p.methods.empty());
  for (const auto& m : p.methods) {
    SCOPED_TRACE(m.method);
    EXPECT_TRUE(meets_goals(m)) << "mean " << m.pos_mean_mm << " mm, max " << m.pos_max_mm << " mm, heading "
                                << m.heading_max_deg << " deg";
    EXPECT_EQ(m.status, 0u) << "sticky status " << m.status;
    std::printf("exam_8h %-13s rows %zu mean %.2e mm max %.2e mm heading max %.2e deg\n", m.method.c_str(), m.rows,
                m.pos_mean_mm, m.pos_max_mm, m.heading_max_deg);
  }
}

}  // namespace
}  // namespace wf::host
