# model/: the fixed-point number type and the bit-accurate capsule datapath (the chip's specification).
# Depends on nothing but the standard library.
add_library(wf_fx INTERFACE)
add_library(wf::fx ALIAS wf_fx)
target_include_directories(wf_fx INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(wf_fx INTERFACE cxx_std_20)

wf_add_present_subdirs()
