# host/sweep: the word-length sweep's building blocks (docs/model.md, "Alternative formats"): a sweep
# point's formats overrides, checked against the datapath's format rules and written as a formats set
# the build compiles (cmake -DWF_FORMATS_DEF).
wf_library(wf_host_sweep STATIC ALIAS wf::host_sweep
  SOURCES formats_point.cpp
  PUBLIC wf::model wf::golden_world
  PRIVATE fmt::fmt)
