// `wcefuse calibrate`'s gyro step on the simulated device: the calibration rotation of a device whose
// gyro sensitivities are drawn from its device seed gives each axis's scale back, within 0.1 %.
#include "golden/algorithms/method1/calibration.hpp"
#include "golden/algorithms/method1/gyro_calibration.hpp"
#include "golden/common/config/load.hpp"
#include "golden/testbed/imu.hpp"
#include "golden/testbed/rng.hpp"
#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"

#include <gtest/gtest.h>

namespace wf::golden::method1 {
namespace {

TEST(GyroScaleDevice, CalibrateRecoversEachSimulatedDevicesSensitivity) {
  Scenario sc = load_scenario("golden/scenarios/calib_rotation.toml");
  ASSERT_GT(sc.imu.gyro_scale_error_rms, 0.0);
  for (const std::uint64_t device : {1u, 2u, 3u, 4u}) {
    sc.info.device_seed = device;
    const RunData run = simulate(sc);  // the scenario's own noise seed
    const Config config = default_config();
    CalibrationConfig cal = calibrate_run(run, 0.0);
    const GyroScaleFit fit = calibrate_gyro_scale(run, config, cal);
    ASSERT_TRUE(fit.ok) << "device " << device;
    // The device as the simulator drew it: its IMU is the first draw of its "imu-errors" stream.
    Rng imu_errors(derive_seed(device, "imu-errors"));
    const Imu imu(sc.imu, Vec3::Zero(), 1.0 / sc.info.sample_rate_hz, imu_errors);
    for (int i = 0; i < 3; ++i) {
      // corrected = s (reading - bias) undoes reading = scale * rate: s * scale = 1.
      EXPECT_NEAR(cal.imu_gyro_scale[static_cast<std::size_t>(i)] * imu.gyro_scale()[i], 1.0, 1e-3)
          << "device " << device << " axis " << i;
    }
  }
}

}  // namespace
}  // namespace wf::golden::method1
