# golden/fusion: MagnetOFuse (complementary filter with dynamic alpha, thesis §5.2.3) and the Method 2
# localizers (magnetic, magnetofuse, odometry-mag) built on golden/magnetic. Floating point.
add_library(wf_golden_fusion magnetofuse.cpp methods.cpp)
add_library(wf::golden_fusion ALIAS wf_golden_fusion)
wf_warnings(wf_golden_fusion)
target_include_directories(wf_golden_fusion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_fusion PUBLIC wf_golden_magnetic wf_golden_core Eigen3::Eigen)
wf_cli_uses(wf_golden_fusion)
