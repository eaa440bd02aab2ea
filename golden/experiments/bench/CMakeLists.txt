# golden/experiments/bench: the thesis's experiments on the simulated testbed (`wcefuse bench thesis`).
wf_library(wf_golden_thesis_bench
  SOURCES thesis_bench.cpp testbed_fit.cpp
  PUBLIC wf_golden_fusion wf_golden_method1 wf_golden_localize wf_golden_config wf::golden_eval wf_golden_world
  PRIVATE wf::golden_io nlohmann_json::nlohmann_json)
