# tests/eval: track evaluation (golden/experiments/eval) and the `wcefuse evaluate` command on a hand-made run.
wf_add_gtest(NAME test_eval
  SOURCES test_evaluate.cpp
  LIBS wf::golden_eval wf::golden_io nlohmann_json::nlohmann_json
  LABELS unit)

# The command line on the hand-made run; the report goes to the build tree, not the source tree.
add_test(NAME test_cli_evaluate
  COMMAND wcefuse evaluate tests/eval/data/handmade --report ${CMAKE_CURRENT_BINARY_DIR}/handmade_report.json
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_cli_evaluate PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "odometry-imu/float +lumen +5 +\\| +0\\.600 ")

# The thesis bench's table arithmetic, rows over seeds and results.json (golden/experiments/bench) on the
# same hand-made run.
wf_add_gtest(NAME test_bench_table
  SOURCES test_bench_table.cpp test_bench_results.cpp
  LIBS wf_golden_thesis_bench wf::golden_eval wf::golden_io nlohmann_json::nlohmann_json
  LABELS unit)
