# tb/cosim: the verilated wf_top (with FST tracing) and the lock-step co-simulation harness against
# the fixed-point model (docs/architecture.md, "Verification").
if(NOT verilator_FOUND)
  message(STATUS "tb/cosim: Verilator not found, RTL co-simulation skipped")
  return()
endif()
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/rtl/wf_formats_pkg.sv)
  message(STATUS "tb/cosim: rtl/wf_formats_pkg.sv not generated yet, RTL co-simulation skipped")
  return()
endif()
include(${PROJECT_SOURCE_DIR}/tb/cmake/WfVerilate.cmake)

wf_rtl_sources(WF_RTL_SOURCES)
wf_verilate_library(NAME wf_vtop TOP wf_top SOURCES ${WF_RTL_SOURCES} TRACE_FST)
if(TARGET wf_formats_pkg)
  add_dependencies(wf_vtop wf_formats_pkg)  # the package is regenerated before verilating
endif()

add_library(wf_tb_cosim STATIC rtl_chip.cpp lockstep.cpp stimulus.cpp)
wf_warnings(wf_tb_cosim)
target_include_directories(wf_tb_cosim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_tb_cosim PUBLIC wf_vtop wf::model)
wf_cli_uses(wf_tb_cosim)
