# golden/fixed_adapter: run data -> chip I/O records -> fixed-point chip model -> tracks; the
# `--arith fixed` localizers. Golden side of the boundary (model/ never includes golden/).
add_library(wf_golden_fixed_adapter STATIC fixed_adapter.cpp precision.cpp golden_traces.cpp sim_run.cpp)
add_library(wf::golden_fixed_adapter ALIAS wf_golden_fixed_adapter)
wf_warnings(wf_golden_fixed_adapter)
target_include_directories(wf_golden_fixed_adapter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_fixed_adapter PUBLIC wf::model wf_golden_method1 wf_golden_fusion
  wf_golden_magnetic wf_golden_localize wf_golden_config wf_golden_core wf_golden_world)
wf_cli_uses(wf_golden_fixed_adapter)
