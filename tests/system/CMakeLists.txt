# tests/system: the SystemC system model (host/system). Its binary links libsystemc, whose main() calls
# sc_main, so GoogleTest runs from tests/cosim/sc_gtest_main.cpp; SystemC elaborates once per process,
# so the binary holds one system run.
if(TARGET wf_tb_cosim)
  # Zero latency, lossless link: the system's track equals `localize --arith rtl`'s, row for row.
  wf_add_gtest(NAME test_system_model MAIN none LABELS cosim
    SOURCES test_system_model.cpp ${PROJECT_SOURCE_DIR}/tests/cosim/sc_gtest_main.cpp
    LIBS wf::host_system wf_tb_cosim wf::golden_io wf::systemc)
  target_compile_definitions(test_system_model PRIVATE WF_TEST_RTL=1)
else()
  # Without the verilated RTL: against `localize --arith fixed` on the fixed-point model.
  wf_add_gtest(NAME test_system_model MAIN none LABELS unit
    SOURCES test_system_model.cpp ${PROJECT_SOURCE_DIR}/tests/cosim/sc_gtest_main.cpp
    LIBS wf::host_system wf::golden_io wf::systemc)
  target_compile_definitions(test_system_model PRIVATE WF_TEST_RTL=0)
endif()
