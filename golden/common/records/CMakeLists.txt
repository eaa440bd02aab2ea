# golden/common/records: the sample records shared by every golden library (header-only).
add_library(wf_golden_core INTERFACE)
add_library(wf::golden_core ALIAS wf_golden_core)
target_include_directories(wf_golden_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_core INTERFACE Eigen3::Eigen)
