# host/sweep: the word-length sweep's building blocks (docs/model.md, "Alternative formats"): a sweep
# point's formats overrides, checked against the datapath's format rules and written as a formats set
# the build compiles (cmake -DWF_FORMATS_DEF).
add_library(wf_host_sweep STATIC formats_point.cpp)
add_library(wf::host_sweep ALIAS wf_host_sweep)
wf_warnings(wf_host_sweep)
target_include_directories(wf_host_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_host_sweep PUBLIC wf::model wf::golden_world PRIVATE fmt::fmt)
