# golden/experiments/eval: track evaluation against the truth of a run (docs/evaluation.md).
add_library(wf_golden_eval STATIC evaluate.cpp report.cpp)
add_library(wf::golden_eval ALIAS wf_golden_eval)
wf_warnings(wf_golden_eval)
target_include_directories(wf_golden_eval PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_eval PUBLIC wf::golden_core wf::golden_io PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
wf_cli_uses(wf_golden_eval)
