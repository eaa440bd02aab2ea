# model/formats: the single definition of formats, registers, status bits and record fields, and the
# generator of rtl/wf_formats_pkg.sv and docs/chip-record.md from it (run at every build; rewrites the file only when it changes).
add_executable(wf_gen_formats gen_sv_pkg.cpp)
wf_warnings(wf_gen_formats)
target_link_libraries(wf_gen_formats PRIVATE wf::model)

# WF_FORMATS_PKG_SV, WF_CHIP_RECORD_MD: cmake/WfFormats.cmake (rtl/ and docs/, or the build tree for an
# alternative formats set).
# An alternative set's package and table are in the build tree: declared as byproducts, so that ninja
# re-checks them after the generator ran and re-verilates the RTL in the same build (not for the chip's set,
# whose files are checked in: a clean must not delete them).
set(wf_formats_byproducts "")
if(WF_FORMATS_DEF)
  set(wf_formats_byproducts BYPRODUCTS ${WF_FORMATS_PKG_SV} ${WF_CHIP_RECORD_MD})
endif()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/wf_formats_pkg.stamp
  ${wf_formats_byproducts}
  COMMAND wf_gen_formats ${WF_FORMATS_PKG_SV} ${WF_CHIP_RECORD_MD}
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/wf_formats_pkg.stamp
  DEPENDS wf_gen_formats
  COMMENT "Generating ${WF_FORMATS_PKG_SV} from the formats set"
  VERBATIM)
add_custom_target(wf_formats_pkg ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/wf_formats_pkg.stamp)
