# tb/cosim: the verilated wf_top and the lock-step co-simulation harness against the fixed-point model
# (docs/architecture.md, "Verification"). Two builds of wf_top: wf_vtop without tracing (every run) and
# wf_vtop_traced with FST tracing (the re-run around a mismatch); docs/rtl.md, "Co-simulation speed".
if(NOT verilator_FOUND)
  message(STATUS "tb/cosim: Verilator not found, RTL co-simulation skipped")
  return()
endif()
if(NOT WF_FORMATS_DEF AND NOT EXISTS ${WF_FORMATS_PKG_SV})  # an alternative set's package is made by the build
  message(STATUS "tb/cosim: rtl/wf_formats_pkg.sv not generated yet, RTL co-simulation skipped")
  return()
endif()
include(${PROJECT_SOURCE_DIR}/tb/cmake/WfVerilate.cmake)

wf_rtl_sources(WF_RTL_SOURCES)
wf_verilate_library(NAME wf_vtop TOP wf_top SOURCES ${WF_RTL_SOURCES})
wf_verilate_library(NAME wf_vtop_traced TOP wf_top PREFIX Vwf_top_traced SOURCES ${WF_RTL_SOURCES} TRACE_FST)
foreach(build fast traced)
  if(build STREQUAL "fast")
    set(vlib wf_vtop)
  else()
    set(vlib wf_vtop_${build})
  endif()
  if(TARGET wf_formats_pkg)
    add_dependencies(${vlib} wf_formats_pkg)  # the package is regenerated before verilating
  endif()
  # Each backend sees only its own build's VM_TRACE switches (PRIVATE), so both link into one program.
  add_library(wf_tb_rtl_${build} STATIC rtl_backend_${build}.cpp)
  wf_warnings(wf_tb_rtl_${build})
  target_include_directories(wf_tb_rtl_${build} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(wf_tb_rtl_${build} PRIVATE ${vlib} PUBLIC wf::model)
endforeach()

add_library(wf_tb_cosim STATIC rtl_chip.cpp lockstep.cpp stimulus.cpp rtl_host_chip.cpp record_pipe.cpp)
wf_warnings(wf_tb_cosim)
target_include_directories(wf_tb_cosim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_tb_cosim PUBLIC wf_tb_rtl_fast wf_tb_rtl_traced wf::model wf::host_chip_driver Threads::Threads)
wf_cli_uses(wf_tb_cosim)
