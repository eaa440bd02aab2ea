# The fixed-point formats the build compiles (docs/model.md, "Alternative formats").
#   WF_FORMATS_DEF  empty: model/formats/formats.def (the chip's formats). A path: an alternative set with the
#                   same formats in the same order (a word-length sweep point). The model library and
#                   every target that links it then compile it (WF_FORMATS_DEF_FILE, on wf_model's interface:
#                   model/datapath/CMakeLists.txt, so a point's build recompiles only the model's users), and
#                   the generated SV package and record table go into the build tree instead of rtl/ and
#                   docs/, so a sweep build never rewrites the checked-in files.
# Sets WF_FORMATS_DEF_ABS (the set's absolute path, empty for the chip's), WF_FORMATS_PKG_SV (the SV package
# the RTL builds use) and WF_CHIP_RECORD_MD (the generated record table).
set(WF_FORMATS_DEF "" CACHE FILEPATH "Alternative formats set (default: model/formats/formats.def)")
if(WF_FORMATS_DEF)
  get_filename_component(wf_formats_def_abs "${WF_FORMATS_DEF}" ABSOLUTE)
  if(NOT EXISTS "${wf_formats_def_abs}")
    message(FATAL_ERROR "WF_FORMATS_DEF: ${WF_FORMATS_DEF}: no such file")
  endif()
  message(STATUS "Formats: ${wf_formats_def_abs} (generated RTL package in the build tree)")
  set(WF_FORMATS_DEF_ABS "${wf_formats_def_abs}")
  set(WF_FORMATS_PKG_SV ${CMAKE_BINARY_DIR}/generated/rtl/wf_formats_pkg.sv)
  set(WF_CHIP_RECORD_MD ${CMAKE_BINARY_DIR}/generated/docs/chip-record.md)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/generated/rtl ${CMAKE_BINARY_DIR}/generated/docs)
  if(NOT EXISTS ${WF_FORMATS_PKG_SV})
    # The verilated RTL is set up at configure time (tb/cosim) and needs the package file then; until the
    # first build writes this set's package, the chip's stands in (same names). The build regenerates it
    # before verilating (wf_formats_pkg is a dependency of the verilated libraries), so no model is built
    # from the stand-in.
    configure_file(${PROJECT_SOURCE_DIR}/rtl/wf_formats_pkg.sv ${WF_FORMATS_PKG_SV} COPYONLY)
  endif()
else()
  set(WF_FORMATS_DEF_ABS "")
  set(WF_FORMATS_PKG_SV ${PROJECT_SOURCE_DIR}/rtl/wf_formats_pkg.sv)
  set(WF_CHIP_RECORD_MD ${PROJECT_SOURCE_DIR}/docs/chip-record.md)
endif()
