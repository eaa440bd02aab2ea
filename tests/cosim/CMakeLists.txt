# tests/cosim: the RTL against its references (label cosim; long streams under label slow).
if(NOT verilator_FOUND)
  message(STATUS "tests/cosim: Verilator not found, RTL tests skipped")
  return()
endif()

# SystemC-linked binaries run GoogleTest from sc_main (libsystemc.so owns main()).
wf_add_gtest(NAME test_rtl_fx_resize MAIN none LABELS cosim
  SOURCES test_rtl_fx_resize.cpp sc_gtest_main.cpp
  LIBS wf_vfx_resize_bank wf::systemc)
