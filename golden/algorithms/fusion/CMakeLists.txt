# golden/algorithms/fusion: MagnetOFuse (complementary filter with dynamic alpha, thesis §5.2.3) and the Method 2
# localizers (magnetic, magnetofuse, odometry-mag) built on golden/algorithms/magnetic. Floating point.
wf_library(wf_golden_fusion ALIAS wf::golden_fusion
  SOURCES magnetofuse.cpp methods.cpp
  PUBLIC wf_golden_magnetic wf_golden_core Eigen3::Eigen)

# The localizer registration needs golden/common/config and golden/algorithms/localize (defined elsewhere in golden/).
if(EXISTS ${PROJECT_SOURCE_DIR}/golden/algorithms/localize/CMakeLists.txt AND EXISTS ${PROJECT_SOURCE_DIR}/golden/common/config/CMakeLists.txt)
  target_sources(wf_golden_fusion PRIVATE register.cpp)
  # method1: the belt's calibration (fit and correction, eq 5.10) lives with the other sensor calibrations.
  target_link_libraries(wf_golden_fusion PUBLIC wf_golden_localize wf_golden_config wf_golden_method1)
endif()

