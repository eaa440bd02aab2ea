# model/datapath (+ model/record, model/formats): the bit-accurate capsule datapath, the chip's
# specification. Standard library and the header-only fx (docs/model.md).
add_library(wf_model STATIC
  normalize.cpp registers.cpp flow_accum.cpp calib.cpp ahrs.cpp heading.cpp fusion.cpp datapath.cpp
  ${PROJECT_SOURCE_DIR}/model/record/chip_record.cpp
  ${PROJECT_SOURCE_DIR}/model/record/trace_io.cpp
  ${PROJECT_SOURCE_DIR}/model/formats/sv_package.cpp)
add_library(wf::model ALIAS wf_model)
target_include_directories(wf_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_model PUBLIC wf::fx)
target_compile_features(wf_model PUBLIC cxx_std_20)
wf_warnings(wf_model)
wf_cli_uses(wf_model)
