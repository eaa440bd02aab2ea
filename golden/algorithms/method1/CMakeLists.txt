# golden/algorithms/method1: Method 1 in floating point (calibration, AHRS, heading, odometry).
add_library(wf_golden_method1 STATIC
  calibration.cpp hardware_ahrs.cpp madgwick.cpp heading.cpp odometry.cpp imu_calibration.cpp output_frame.cpp
  method1.cpp register.cpp live_odometry.cpp)
add_library(wf::golden_method1 ALIAS wf_golden_method1)
wf_warnings(wf_golden_method1)
target_include_directories(wf_golden_method1 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_method1 PUBLIC wf_golden_core wf_golden_config wf_golden_localize
                      PRIVATE fmt::fmt)
wf_cli_uses(wf_golden_method1)
