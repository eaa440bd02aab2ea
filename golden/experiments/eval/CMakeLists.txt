# golden/experiments/eval: track evaluation against the truth of a run (docs/evaluation.md).
wf_library(wf_golden_eval STATIC ALIAS wf::golden_eval
  SOURCES evaluate.cpp report.cpp
  PUBLIC wf::golden_core wf::golden_io
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
