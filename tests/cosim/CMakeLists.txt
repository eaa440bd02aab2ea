# tests/cosim: the RTL against its references (label cosim; long streams under label slow).
if(NOT verilator_FOUND)
  message(STATUS "tests/cosim: Verilator not found, RTL tests skipped")
  return()
endif()

# SystemC-linked binaries run GoogleTest from sc_main (libsystemc.so owns main()).
wf_add_gtest(NAME test_rtl_fx_resize MAIN none LABELS cosim
  SOURCES test_rtl_fx_resize.cpp sc_gtest_main.cpp
  LIBS wf_vfx_resize_bank wf::systemc wf::fx)

if(TARGET wf_tb_cosim)
  # wf_top against the fixed model: corner cases and 100 000 random samples (label cosim) ...
  wf_add_gtest(NAME test_cosim_top LABELS cosim SOURCES test_cosim_top.cpp LIBS wf_tb_cosim)
  # ... and 1 000 000 random samples (label slow).
  wf_add_gtest(NAME test_cosim_top_slow LABELS slow TIMEOUT 3600 SOURCES test_cosim_top.cpp LIBS wf_tb_cosim)
  target_compile_definitions(test_cosim_top_slow PRIVATE WF_COSIM_RANDOM_SAMPLES=1000000)
  # Every scenario of golden/scenarios/ x every chip method, RTL against the recorded model outputs
  # (label cosim; exam_8h alone under label slow).
  wf_add_gtest(NAME test_cosim_scenarios LABELS cosim TIMEOUT 1200 SOURCES test_cosim_scenarios.cpp
    LIBS wf_tb_cosim wf::host_chip_driver)
  wf_add_gtest(NAME test_cosim_scenarios_slow LABELS slow TIMEOUT 3600 SOURCES test_cosim_scenarios.cpp
    LIBS wf_tb_cosim wf::host_chip_driver)
  target_compile_definitions(test_cosim_scenarios_slow PRIVATE WF_COSIM_SCENARIOS_SLOW=1)
  # --arith rtl tracks identical to --arith fixed for the three methods (label cosim).
  wf_add_gtest(NAME test_rtl_arith LABELS cosim SOURCES test_rtl_arith.cpp LIBS wf_tb_cosim wf::host_chip_driver)
  # Samples/s of the lock-step co-simulation, the verilated chip alone and the model on one golden trace.
  wf_add_bench(NAME bench_cosim SOURCES ${PROJECT_SOURCE_DIR}/tests/bench/bench_cosim.cpp LIBS wf_tb_cosim)
endif()
