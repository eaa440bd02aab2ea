# tests/magnetic: the host magnetic solver (golden/algorithms/magnetic) and its benchmark.
wf_add_gtest(NAME test_magnetic_model SOURCES test_magnetic_model.cpp LIBS wf_golden_magnetic LABELS unit)
wf_add_gtest(NAME test_magnetic_solvers SOURCES test_magnetic_solvers.cpp LIBS wf_golden_magnetic LABELS unit)
wf_add_bench(NAME bench_magnetic SOURCES ${PROJECT_SOURCE_DIR}/tests/bench/bench_magnetic.cpp LIBS wf_golden_magnetic)
if(TARGET bench_magnetic)
  # The benchmark runs scripts/baseline_scipy_lm.py from the source tree for its ratio.
  target_compile_definitions(bench_magnetic PRIVATE WF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
wf_add_gtest(NAME test_magnetic_pso_rate SOURCES test_magnetic_pso_rate.cpp LIBS wf_golden_magnetic LABELS slow)
wf_add_gtest(NAME test_magnetic_tracker SOURCES test_magnetic_tracker.cpp LIBS wf_golden_magnetic LABELS unit)
