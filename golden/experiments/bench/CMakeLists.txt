# golden/experiments/bench: the thesis's experiments on the simulated testbed (`wcefuse bench thesis`).
add_library(wf_golden_thesis_bench thesis_bench.cpp)
wf_warnings(wf_golden_thesis_bench)
target_include_directories(wf_golden_thesis_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_thesis_bench PUBLIC wf_golden_fusion wf_golden_localize wf_golden_config
  wf::golden_eval wf_golden_world PRIVATE wf::golden_io)
wf_cli_uses(wf_golden_thesis_bench)
