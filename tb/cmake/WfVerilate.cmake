# wf_verilate_library(NAME lib TOP module SOURCES f.sv ... [PREFIX Vclass] [TRACE_FST] [SYSTEMC] [ARGS ...])
# A static library holding one verilated model (C++ class PREFIX, default V<module>; two builds of one
# module in one program need two prefixes). Verilator's -O3 and the fast X handling optimize the model;
# its per-cycle code is compiled with -O3 as well (the build type's -O2 would leave it slower). Tracing
# is compiled into every evaluation, so only a build made for waveforms should pass TRACE_FST. Verilator's generated C++ is third-party code: it is
# compiled without wf_warnings (it would not pass -Wold-style-cast/-Wshadow), and its headers reach the
# project's own targets as SYSTEM includes so they do not trip our -Werror either.
# Verilator 5.006's verilate() knows TRACE and TRACE_FST only (TRACE_VCD is silently ignored).
include_guard(GLOBAL)

# The RTL file list in dependency order, shared with scripts/checks/30-rtl.sh and scripts/syn/.
function(wf_rtl_sources out_var)
  file(STRINGS ${PROJECT_SOURCE_DIR}/rtl/wf_rtl.f lines REGEX "^[^#].*\\.sv$")
  # A file added to the list re-runs the configure step, not only a changed one.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/rtl/wf_rtl.f)
  set(files "")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    if(line STREQUAL "rtl/wf_formats_pkg.sv")
      list(APPEND files ${WF_FORMATS_PKG_SV})  # the build's formats set (cmake/WfFormats.cmake)
    else()
      list(APPEND files ${PROJECT_SOURCE_DIR}/${line})
    endif()
  endforeach()
  set(${out_var} ${files} PARENT_SCOPE)
endfunction()

function(wf_verilate_library)
  cmake_parse_arguments(V "TRACE_FST;SYSTEMC" "NAME;TOP;PREFIX" "SOURCES;ARGS" ${ARGN})
  if(NOT V_PREFIX)
    set(V_PREFIX V${V_TOP})
  endif()
  add_library(${V_NAME} STATIC)
  set(flags "")
  if(V_TRACE_FST)
    list(APPEND flags TRACE_FST)
  endif()
  if(V_SYSTEMC)
    list(APPEND flags SYSTEMC)
    target_link_libraries(${V_NAME} PUBLIC wf::systemc)
  endif()
  verilate(${V_NAME} ${flags}
    TOP_MODULE ${V_TOP}
    PREFIX ${V_PREFIX}
    SOURCES ${PROJECT_SOURCE_DIR}/rtl/lint.vlt ${V_SOURCES}
    OPT_FAST -O3
    VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wno-fatal ${V_ARGS})
  set_target_properties(${V_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  get_target_property(dirs ${V_NAME} INCLUDE_DIRECTORIES)
  set_target_properties(${V_NAME} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${dirs}")
  # The VM_* switches must be visible to every TU that includes the verilated headers.
  get_target_property(trace ${V_NAME} VERILATOR_TRACE)
  get_target_property(fst ${V_NAME} VERILATOR_TRACE_FST)
  target_compile_definitions(${V_NAME} INTERFACE
    VM_TRACE=$<BOOL:${trace}> VM_TRACE_FST=$<BOOL:${fst}> VM_SC=$<BOOL:${V_SYSTEMC}>)
endfunction()
