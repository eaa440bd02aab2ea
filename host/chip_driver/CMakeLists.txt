# host/chip_driver: run data -> chip I/O records -> fixed-point chip model -> tracks; the
# `--arith fixed` localizers. Host side of the chip boundary (model/ never includes golden/ or host/).
wf_library(wf_host_chip_driver STATIC ALIAS wf::host_chip_driver
  SOURCES chip_driver.cpp precision.cpp golden_traces.cpp sim_run.cpp run_trace.cpp
  PUBLIC wf::model wf_golden_method1 wf_golden_fusion wf_golden_magnetic wf_golden_localize wf_golden_config
         wf_golden_core wf_golden_world wf::golden_eval wf::golden_io)
