# tests/fusion: MagnetOFuse and the Method 2 localizers (golden/algorithms/fusion).
wf_add_gtest(NAME test_fusion SOURCES test_fusion.cpp LIBS wf_golden_fusion LABELS unit)
if(EXISTS ${PROJECT_SOURCE_DIR}/golden/algorithms/localize/CMakeLists.txt AND EXISTS ${PROJECT_SOURCE_DIR}/golden/common/config/CMakeLists.txt)
  wf_add_gtest(NAME test_method2_register SOURCES test_method2_register.cpp LIBS wf_golden_fusion LABELS unit)
endif()
