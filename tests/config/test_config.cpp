// Configuration: thesis.toml equals the struct defaults, has every key of both methods, and a wrong
// key, type or value is an error naming file, line and key.
#include "golden/common/config/load.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <initializer_list>

namespace wf::golden {
namespace {

/// The message of the ConfigError that `fn` throws ("" if none).
template <class F>
std::string error_of(F fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, ThesisTomlEqualsStructDefaults) {
  const Config file = default_config();
  const Config code;
  EXPECT_EQ(file.fusion.alpha_min, code.fusion.alpha_min);
  EXPECT_EQ(file.fusion.alpha_max, code.fusion.alpha_max);
  EXPECT_EQ(file.fusion.disp_alpha_max, code.fusion.disp_alpha_max);
  EXPECT_EQ(file.fusion.dx_coef, code.fusion.dx_coef);
  EXPECT_EQ(file.belt.sensor_positions_cm, code.belt.sensor_positions_cm);
  EXPECT_EQ(file.belt.sample_period_s, code.belt.sample_period_s);
  EXPECT_EQ(file.magnet.moment_Am2, code.magnet.moment_Am2);
  EXPECT_EQ(file.optimizer.pso_c1, code.optimizer.pso_c1);
  EXPECT_EQ(file.optimizer.pso_c2, code.optimizer.pso_c2);
  EXPECT_EQ(file.optimizer.pso_w, code.optimizer.pso_w);
  EXPECT_EQ(file.optimizer.pso_particles, code.optimizer.pso_particles);
  EXPECT_EQ(file.optimizer.pso_iterations, code.optimizer.pso_iterations);
  EXPECT_EQ(file.optimizer.bounds_lower, code.optimizer.bounds_lower);
  EXPECT_EQ(file.optimizer.bounds_upper, code.optimizer.bounds_upper);
  EXPECT_EQ(file.optimizer.max_opt_cycle, code.optimizer.max_opt_cycle);
  EXPECT_EQ(file.optimizer.opt_avg_sample_num, code.optimizer.opt_avg_sample_num);
  EXPECT_EQ(file.optimizer.update_loc_interval_ms, code.optimizer.update_loc_interval_ms);
  EXPECT_EQ(file.capsule.optic_sensor_num, code.capsule.optic_sensor_num);
  EXPECT_EQ(file.capsule.timer_hz, code.capsule.timer_hz);
  EXPECT_EQ(file.capsule.sample_period_s, code.capsule.sample_period_s);
  EXPECT_EQ(file.capsule.imu_long_axis, code.capsule.imu_long_axis);
  EXPECT_EQ(file.ahrs.algorithm, code.ahrs.algorithm);
  EXPECT_EQ(file.ahrs.gain, code.ahrs.gain);
  EXPECT_EQ(file.ahrs.initial_gain, code.ahrs.initial_gain);
  EXPECT_EQ(file.ahrs.initialisation_period_s, code.ahrs.initialisation_period_s);
  EXPECT_EQ(file.ahrs.gyroscope_range_dps, code.ahrs.gyroscope_range_dps);
  EXPECT_EQ(file.ahrs.acceleration_rejection_deg, code.ahrs.acceleration_rejection_deg);
  EXPECT_EQ(file.ahrs.magnetic_rejection_deg, code.ahrs.magnetic_rejection_deg);
  EXPECT_EQ(file.ahrs.recovery_trigger_period_s, code.ahrs.recovery_trigger_period_s);
  EXPECT_EQ(file.ahrs.madgwick_beta, code.ahrs.madgwick_beta);
  EXPECT_EQ(file.ahrs.kalman.gyro_noise_dps, code.ahrs.kalman.gyro_noise_dps);
  EXPECT_EQ(file.ahrs.kalman.tilt_noise_deg, code.ahrs.kalman.tilt_noise_deg);
  EXPECT_EQ(file.ahrs.kalman.gd_rate_gain, code.ahrs.kalman.gd_rate_gain);
  EXPECT_EQ(file.ahrs.kalman.gd_step_floor_deg, code.ahrs.kalman.gd_step_floor_deg);
  EXPECT_EQ(file.ahrs.kalman.gd_iterations, code.ahrs.kalman.gd_iterations);
  EXPECT_EQ(file.ahrs.kalman.mag_heading_noise_deg, code.ahrs.kalman.mag_heading_noise_deg);
  EXPECT_EQ(file.ahrs.kalman.initial_attitude_sd_deg, code.ahrs.kalman.initial_attitude_sd_deg);
  EXPECT_EQ(file.ahrs.gyro_bias_still_s, code.ahrs.gyro_bias_still_s);
  EXPECT_EQ(file.ahrs.gyro_bias_still_max_std_dps, code.ahrs.gyro_bias_still_max_std_dps);
  EXPECT_EQ(file.odometry.min_squal, code.odometry.min_squal);
  EXPECT_EQ(file.odometry.combine, code.odometry.combine);
  EXPECT_EQ(file.odometry.start_position_mm, code.odometry.start_position_mm);
  EXPECT_EQ(file.odometry.frame_yaw_deg, code.odometry.frame_yaw_deg);
  EXPECT_EQ(file.odometry.start_heading, code.odometry.start_heading);
  EXPECT_EQ(file.capsule.mag_full_scale_uT, code.capsule.mag_full_scale_uT);
  EXPECT_EQ(file.calibration.imu_mag_s, code.calibration.imu_mag_s);
  EXPECT_EQ(file.calibration.imu_mag_b_uT, code.calibration.imu_mag_b_uT);
  EXPECT_EQ(file.calibration.imu_gyro_bias_dps, code.calibration.imu_gyro_bias_dps);
  EXPECT_EQ(file.calibration.belt_offsets_uT, code.calibration.belt_offsets_uT);
  EXPECT_EQ(file.calibration.imu_accel_s, code.calibration.imu_accel_s);
  EXPECT_EQ(file.calibration.imu_accel_b_mps2, code.calibration.imu_accel_b_mps2);
  EXPECT_EQ(file.system.fix_latency_ms, code.system.fix_latency_ms);
}

TEST(Config, ThesisValuesOfFig512) {
  const Config c = default_config();
  EXPECT_EQ(c.fusion.alpha_min, 0.01);
  EXPECT_EQ(c.fusion.alpha_max, 0.1);
  EXPECT_EQ(c.fusion.disp_alpha_max, 70);
  EXPECT_EQ(c.fusion.dx_coef, 0.0035);
  ASSERT_EQ(c.belt.sensor_positions_cm.size(), 9u);
  EXPECT_EQ(c.belt.sensor_positions_cm[0], (Triple{10, 10, 0}));
  EXPECT_EQ(c.belt.sensor_positions_cm[8], (Triple{0, 0, 0}));
  EXPECT_EQ(c.optimizer.pso_particles, 150);
  EXPECT_EQ(c.optimizer.bounds_lower[0], -3);
  EXPECT_EQ(c.optimizer.bounds_upper[5], 1);
  EXPECT_EQ(c.optimizer.update_loc_interval_ms, 100);
}

TEST(Config, CheckedInFileMatchesCompiledText) {
  std::ifstream in("golden/common/config/thesis.toml");
  ASSERT_TRUE(in) << "tests run from the repository root";
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, std::string(thesis_toml_text()));
}

TEST(Config, PartialOverride) {
  Config c = default_config();
  apply_config_text(c, "[ahrs]\ngain = 0.25\nalgorithm = \"madgwick\"\n[fusion]\ndx_coef = 0.004\n", "o.toml");
  EXPECT_EQ(c.ahrs.gain, 0.25);
  EXPECT_EQ(c.ahrs.algorithm, "madgwick");
  EXPECT_EQ(c.fusion.dx_coef, 0.004);
  EXPECT_EQ(c.fusion.alpha_max, 0.1);  // untouched
}

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  Config c;
  const std::string e = error_of([&] { apply_config_text(c, "[fusion]\nalpha_min = 0.1\nalpha_mni = 2\n", "x.toml"); });
  EXPECT_NE(e.find("x.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("alpha_mni"), std::string::npos) << e;
  EXPECT_EQ(c.fusion.alpha_min, Config{}.fusion.alpha_min);  // nothing applied on error
}

/// A configuration text the loader must refuse, and what its error must name.
struct Refused {
  const char* text;   // the TOML, read as "t.toml"
  const char* where;  // "t.toml:line" the error names ("" = not checked)
  const char* key;    // the key the error names
};

/// Each text is refused with an error naming its place and key.
void expect_refused(std::initializer_list<Refused> cases) {
  for (const Refused& k : cases) {
    Config c;
    const std::string e = error_of([&] { apply_config_text(c, k.text, "t.toml"); });
    EXPECT_NE(e.find(k.where), std::string::npos) << k.text << " -> " << e;
    EXPECT_NE(e.find(k.key), std::string::npos) << k.text << " -> " << e;
  }
}

TEST(Config, UnknownSection) { expect_refused({{"\n[fuson]\nalpha_min = 0.1\n", "t.toml:2", "fuson"}}); }

TEST(Config, WrongTypeNamesFileLineAndKey) {
  expect_refused({
      {"[optimizer]\n\npso_particles = 1.5\n", "t.toml:3", "pso_particles"},
      {"[belt]\nsensor_positions_cm = [[1, 2], [3, 4, 5]]\n", "", "sensor_positions_cm[0]"},
      {"[ahrs]\ngain = \"high\"\n", "t.toml:2", "gain"},
  });
}

TEST(Config, BadValueNamesKey) {
  expect_refused({
      {"[fusion]\ndx_coef = -1\n", "t.toml:2", "dx_coef"},
      {"[ahrs]\nalgorithm = \"ekf\"\n", "", "algorithm"},
      {"[capsule]\ntimer_hz = nan\n", "", "timer_hz"},
  });
}

TEST(Config, ValidationTableNamesFileLineAndKey) {
  expect_refused({
      {"[fusion]\nalpha_min = nan\n", "t.toml:2", "alpha_min"},
      {"[fusion]\nalpha_min = 0.5\nalpha_max = 0.2\n", "t.toml:3", "alpha_max"},
      {"[fusion]\nalpha_min = 0.5\n", "t.toml:2", "alpha_min"},  // above the default alpha_max
      {"[optimizer]\npso_particles = 0\n", "t.toml:2", "pso_particles"},
      {"[optimizer]\npso_iterations = 2000000000\n", "t.toml:2", "pso_iterations"},
      {"[optimizer]\nbounds_upper = [inf, 15, 15, 1, 1, 1]\n", "t.toml:2", "bounds_upper"},
      {"[optimizer]\nbounds_upper = [15, 15, 15, 1, 1, 2]\n", "t.toml:2", "bounds_upper"},
      {"[optimizer]\n\nbounds_upper = [-5, 15, 15, 1, 1, 1]\n", "t.toml:3", "bounds_upper"},
      {"[magnet]\nmoment_Am2 = 0\n", "t.toml:2", "moment_Am2"},
      {"[calibration]\nimu_gyro_bias_dps = [1e9, 0, 0]\n", "t.toml:2", "imu_gyro_bias_dps"},
      {"[belt]\nsensor_positions_cm = []\n", "t.toml:2", "sensor_positions_cm"},
      {"[ahrs]\ngain = -inf\n", "t.toml:2", "gain"},
  });
}

TEST(Config, SyntaxErrorNamesLine) {
  Config c;
  const std::string e = error_of([&] { apply_config_text(c, "[fusion]\nalpha_min = = 1\n", "s.toml"); });
  EXPECT_NE(e.find("s.toml:2"), std::string::npos) << e;
}

TEST(Config, MissingFile) {
  Config c;
  const std::string e = error_of([&] { apply_config_file(c, "/nonexistent/cfg.toml"); });
  EXPECT_NE(e.find("/nonexistent/cfg.toml"), std::string::npos) << e;
}

TEST(Config, CalibrationRoundTrip) {
  CalibrationConfig cal;
  cal.imu_mag_s = {{{1.1, 0.01, -0.02}, {0.01, 0.95, 0.003}, {-0.02, 0.003, 1.0 / 3.0}}};
  cal.imu_mag_b_uT = {12.5, -3.25, 40.125};
  cal.imu_gyro_bias_dps = {0.1, -0.2, 0.3};
  cal.belt_offsets_uT = {{1, 2, 3}, {4, 5, 6}};
  cal.imu_accel_s = {{{1.01, 0, 0}, {0, 0.99, 0.002}, {0, 0.002, 1}}};
  cal.imu_accel_b_mps2 = {0.1, -0.2, 0.05};
  cal.belt_mag_s = {{{{1.02, 0.001, 0}, {0.001, 0.98, 0}, {0, 0, 1}}}, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1.0 / 7.0}}}};
  cal.belt_mag_b_uT = {{0.5, -1, 2}, {3, 4, -5.25}};
  Config c;
  apply_config_text(c, calibration_to_toml(cal), "cal.toml");
  EXPECT_EQ(c.calibration.imu_mag_s, cal.imu_mag_s);
  EXPECT_EQ(c.calibration.imu_mag_b_uT, cal.imu_mag_b_uT);
  EXPECT_EQ(c.calibration.imu_gyro_bias_dps, cal.imu_gyro_bias_dps);
  EXPECT_EQ(c.calibration.belt_offsets_uT, cal.belt_offsets_uT);
  EXPECT_EQ(c.calibration.imu_accel_s, cal.imu_accel_s);
  EXPECT_EQ(c.calibration.imu_accel_b_mps2, cal.imu_accel_b_mps2);
  EXPECT_EQ(c.calibration.belt_mag_s, cal.belt_mag_s);
  EXPECT_EQ(c.calibration.belt_mag_b_uT, cal.belt_mag_b_uT);
  Config bad;  // one S without its b
  const std::string e = error_of([&] {
    apply_config_text(bad, "[calibration]\nbelt_mag_s = [[[1, 0, 0], [0, 1, 0], [0, 0, 1]]]\n", "bad.toml");
  });
  EXPECT_NE(e.find("belt_mag_s"), std::string::npos) << e;
}

TEST(Config, CalibrationNamesItsDevice) {
  CalibrationConfig cal;
  EXPECT_EQ(calibration_to_toml(cal).find("device_seed"), std::string::npos);  // no device: no key
  Config none;
  apply_config_text(none, calibration_to_toml(cal), "cal.toml");
  EXPECT_FALSE(none.calibration.device_seed.has_value());
  cal.device_seed = 7;
  Config c;
  apply_config_text(c, calibration_to_toml(cal), "cal.toml");
  EXPECT_EQ(c.calibration.device_seed, std::optional<std::uint64_t>(7));
  Config later;  // a later layer that names no device keeps the earlier one's
  apply_config_text(later, calibration_to_toml(cal), "cal.toml");
  apply_config_text(later, "[calibration]\nimu_gyro_scale = [1, 1, 1]\n", "more.toml");
  EXPECT_EQ(later.calibration.device_seed, std::optional<std::uint64_t>(7));
  for (const char* bad : {"[calibration]\ndevice_seed = -1\n", "[calibration]\ndevice_seed = 1.5\n"}) {
    Config b;
    const std::string e = error_of([&] { apply_config_text(b, bad, "bad.toml"); });
    EXPECT_NE(e.find("bad.toml:2"), std::string::npos) << e;
    EXPECT_NE(e.find("device_seed"), std::string::npos) << e;
  }
}

TEST(Config, CalibrationOfAnotherDeviceIsAMismatch) {
  EXPECT_EQ(calibration_device_mismatch(std::nullopt, 3), "");  // a calibration naming no device applies to any run
  EXPECT_EQ(calibration_device_mismatch(1, 1), "");
  EXPECT_EQ(calibration_device_mismatch(1, std::nullopt), "");  // a run without meta.json: unknown device
  const std::string why = calibration_device_mismatch(1, 2);
  EXPECT_NE(why.find("device seed 1"), std::string::npos) << why;
  EXPECT_NE(why.find("device seed 2"), std::string::npos) << why;
}

}  // namespace
}  // namespace wf::golden
