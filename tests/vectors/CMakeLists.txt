# tests/vectors: the pin-level vector generator (host/vectors): script and cycle counts, the streamed files
# against the in-memory set, the model-driven corner script; and its speed (bench_vectors).
if(TARGET wf_host_vectors)
  wf_add_gtest(NAME test_vectors_generator SOURCES test_vectors_generator.cpp
    LIBS wf::host_vectors wf::host_chip_driver LABELS unit)
  wf_add_bench(NAME bench_vectors SOURCES ${PROJECT_SOURCE_DIR}/tests/bench/bench_vectors.cpp
    LIBS wf::host_vectors wf::host_chip_driver)
endif()
