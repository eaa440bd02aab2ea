# tb/units: verilated wrappers around single RTL building blocks, for unit tests against references.
if(NOT verilator_FOUND)
  message(STATUS "tb/units: Verilator not found, RTL unit benches skipped")
  return()
endif()
include(${PROJECT_SOURCE_DIR}/tb/cmake/WfVerilate.cmake)

# wf_fx_resize in every quantization/overflow mode, checked against sc_fixed (tests/cosim); the mode
# codes come from the generated package.
wf_verilate_library(NAME wf_vfx_resize_bank TOP wf_fx_resize_bank
  SOURCES ${WF_FORMATS_PKG_SV} ${PROJECT_SOURCE_DIR}/rtl/wf_fx_resize.sv
          ${CMAKE_CURRENT_SOURCE_DIR}/wf_fx_resize_bank.sv)
