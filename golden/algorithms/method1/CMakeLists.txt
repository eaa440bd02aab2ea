# golden/algorithms/method1: Method 1 in floating point (calibration, AHRS, heading, odometry).
wf_library(wf_golden_method1 STATIC ALIAS wf::golden_method1
  SOURCES calibration.cpp gyro_calibration.cpp hardware_ahrs.cpp madgwick.cpp kalman_ahrs.cpp heading.cpp odometry.cpp imu_calibration.cpp
          output_frame.cpp method1.cpp register.cpp live_odometry.cpp
  PUBLIC wf_golden_core wf_golden_config wf_golden_localize
  PRIVATE fmt::fmt)
