# golden/algorithms/localize: the method registry behind `wcefuse localize` (methods register explicitly).
wf_library(wf_golden_localize STATIC ALIAS wf::golden_localize
  SOURCES registry.cpp
  PUBLIC wf_golden_core wf_golden_config)
