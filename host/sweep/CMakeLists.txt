# host/sweep: the word-length sweep (docs/sweep.md, docs/model.md "Alternative formats"): a sweep point's
# formats overrides, checked against the datapath's format rules and written as a formats set the build
# compiles (cmake -DWF_FORMATS_DEF); the sweep manifest and its points; the point job; the local (GNU
# parallel) and Slurm runners; the per-set sign-off job (scripts/syn/signoff.sh); the merged table.
wf_library(wf_host_sweep STATIC ALIAS wf::host_sweep
  SOURCES formats_point.cpp manifest.cpp point.cpp process.cpp runner.cpp signoff.cpp
  PUBLIC wf::model wf::golden_world wf::host_chip_driver
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json wf::golden_io)
