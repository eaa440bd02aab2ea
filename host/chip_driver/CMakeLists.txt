# host/chip_driver: run data -> chip I/O records -> fixed-point chip model -> tracks; the
# `--arith fixed` localizers. Host side of the chip boundary (model/ never includes golden/ or host/).
add_library(wf_host_chip_driver STATIC chip_driver.cpp precision.cpp golden_traces.cpp sim_run.cpp run_trace.cpp)
add_library(wf::host_chip_driver ALIAS wf_host_chip_driver)
wf_warnings(wf_host_chip_driver)
target_include_directories(wf_host_chip_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_host_chip_driver PUBLIC wf::model wf_golden_method1 wf_golden_fusion
  wf_golden_magnetic wf_golden_localize wf_golden_config wf_golden_core wf_golden_world wf::golden_eval wf::golden_io)
wf_cli_uses(wf_host_chip_driver)
