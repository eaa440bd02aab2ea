# golden/algorithms/fusion: MagnetOFuse (complementary filter with dynamic alpha, thesis §5.2.3) and the Method 2
# localizers (magnetic, magnetofuse, odometry-mag) built on golden/algorithms/magnetic. Floating point.
add_library(wf_golden_fusion magnetofuse.cpp methods.cpp)
add_library(wf::golden_fusion ALIAS wf_golden_fusion)
wf_warnings(wf_golden_fusion)
target_include_directories(wf_golden_fusion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_fusion PUBLIC wf_golden_magnetic wf_golden_core Eigen3::Eigen)
wf_cli_uses(wf_golden_fusion)

# The localizer registration needs golden/common/config and golden/algorithms/localize (defined elsewhere in golden/).
if(EXISTS ${PROJECT_SOURCE_DIR}/golden/algorithms/localize/CMakeLists.txt AND EXISTS ${PROJECT_SOURCE_DIR}/golden/common/config/CMakeLists.txt)
  target_sources(wf_golden_fusion PRIVATE register.cpp)
  target_link_libraries(wf_golden_fusion PUBLIC wf_golden_localize wf_golden_config)
endif()

