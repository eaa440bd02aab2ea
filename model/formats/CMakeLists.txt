# model/formats: the single definition of formats, registers, status bits and record fields, and the
# generator of rtl/wf_formats_pkg.sv and docs/chip-record.md from it (run at every build; rewrites the file only when it changes).
add_executable(wf_gen_formats gen_sv_pkg.cpp)
wf_warnings(wf_gen_formats)
target_link_libraries(wf_gen_formats PRIVATE wf::model)

set(WF_FORMATS_PKG ${PROJECT_SOURCE_DIR}/rtl/wf_formats_pkg.sv)
set(WF_CHIP_RECORD_MD ${PROJECT_SOURCE_DIR}/docs/chip-record.md)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/wf_formats_pkg.stamp
  COMMAND wf_gen_formats ${WF_FORMATS_PKG} ${WF_CHIP_RECORD_MD}
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/wf_formats_pkg.stamp
  DEPENDS wf_gen_formats
  COMMENT "Generating rtl/wf_formats_pkg.sv from model/formats/*.def"
  VERBATIM)
add_custom_target(wf_formats_pkg ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/wf_formats_pkg.stamp)
