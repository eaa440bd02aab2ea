# tests/sweep: the word-length sweep (host/sweep, docs/sweep.md): a point's formats overrides read strictly,
# the format rules enforced with the rule named, the formats-set file the build compiles; manifests and
# point ids; the per-set sign-off job's result joined to the table (a fake result); the local runner end to end (the 4-point smoke sweep) and, under `slow`, the Slurm runner on
# a single-node Slurm the test starts itself; the thesis bench's seeds on both runners (under `slow`); the
# study's set-by-set driver.
wf_add_gtest(NAME test_sweep_formats_point SOURCES test_formats_point.cpp LIBS wf::host_sweep LABELS unit)
wf_add_gtest(NAME test_sweep_manifest SOURCES test_sweep_manifest.cpp LIBS wf::host_sweep LABELS unit)
wf_add_gtest(NAME test_sweep_signoff SOURCES test_sweep_signoff.cpp LIBS wf::host_sweep wf::golden_io LABELS unit)
# The tests that run the wcefuse program itself. The slow ones are not defined in a unit-tests-only build (the
# asan preset), hence the TARGET check before their definitions.
if(TARGET wcefuse)
  wf_add_gtest(NAME test_sweep_local SOURCES test_sweep_local.cpp LABELS unit TIMEOUT 180)
  # `bench thesis --seeds 2` on the local runner against the one-process loop (docs/sweep.md, "The bench on
  # the runners"): about 23 s here (load 7), so under `slow`.
  wf_add_gtest(NAME test_bench_seeds SOURCES test_bench_seeds.cpp LABELS slow TIMEOUT 300)
  wf_add_gtest(NAME test_sweep_slurm SOURCES test_sweep_slurm.cpp LABELS slow TIMEOUT 300)
  foreach(test IN ITEMS test_sweep_local test_bench_seeds test_sweep_slurm)
    if(TARGET ${test})
      target_compile_definitions(${test} PRIVATE WF_WCEFUSE_DIR="$<TARGET_FILE_DIR:wcefuse>")
      add_dependencies(${test} wcefuse)
    endif()
  endforeach()
endif()
# The trade-off page's generator (scripts/plot/tradeoff.py, docs/tradeoff.md) on a hand-made sweep.json, so it stays
# runnable; Debian's python3 (numpy, matplotlib), the page and PNGs into the build tree.
if(EXISTS /usr/bin/python3)
  add_test(NAME test_tradeoff_page
    COMMAND /usr/bin/python3 tests/sweep/test_tradeoff.py ${CMAKE_CURRENT_BINARY_DIR}/tradeoff
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_tradeoff_page PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "test_tradeoff: ok")
  # The study's page (docs/tradeoff.md) is what scripts/plot/tradeoff_study.sh writes from the committed
  # results (study/results/precision) and findings (study/precision_findings.md).
  add_test(NAME test_study_page
    COMMAND bash tests/sweep/test_study_page.sh ${CMAKE_CURRENT_BINARY_DIR}/study_page
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_study_page PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "test_study_page: ok")
  # The study's set-by-set driver (scripts/study_by_set.py, docs/sweep.md) against a stand-in wcefuse that
  # logs its calls: the order of builds and jobs, the failure of one set, the final merge.
  add_test(NAME test_study_by_set
    COMMAND /usr/bin/python3 tests/sweep/test_study_by_set.py ${CMAKE_CURRENT_BINARY_DIR}/study_by_set
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_study_by_set PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "test_study_by_set: ok")
endif()
