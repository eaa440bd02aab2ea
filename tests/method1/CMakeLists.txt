# tests/method1: calibration, AHRS, heading, odometry and the Method 1 pipeline on synthetic data.
wf_add_gtest(NAME test_method1
  SOURCES test_ahrs.cpp test_heading.cpp test_calibration.cpp test_gyro_calibration.cpp test_gyro_scale_device.cpp
          test_odometry.cpp
  LIBS wf_golden_method1 wf_golden_config wf::golden_world
  LABELS unit)
