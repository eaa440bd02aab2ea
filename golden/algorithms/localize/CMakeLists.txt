# golden/algorithms/localize: the method registry behind `wcefuse localize` (methods register explicitly).
add_library(wf_golden_localize STATIC registry.cpp)
add_library(wf::golden_localize ALIAS wf_golden_localize)
wf_warnings(wf_golden_localize)
target_include_directories(wf_golden_localize PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_localize PUBLIC wf_golden_core wf_golden_config)
wf_cli_uses(wf_golden_localize)
