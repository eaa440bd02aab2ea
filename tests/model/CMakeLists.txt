# tests/model: the bit-accurate datapath model (formats, nonlinear steps, record, blocks) and its bench.
wf_add_gtest(NAME test_model_formats SOURCES test_model_formats.cpp LIBS wf::model LABELS unit)
# Every datapath cast (model/datapath/cast_sites.def) and to_raw against sc_fixed; runs from sc_main.
wf_add_gtest(NAME test_model_casts_systemc SOURCES test_model_casts_systemc.cpp LIBS wf::model wf::systemc
  MAIN none LABELS unit)
wf_add_gtest(NAME test_model_normalize SOURCES test_model_normalize.cpp LIBS wf::model LABELS unit)
wf_add_gtest(NAME test_model_isqrt_exhaustive SOURCES test_model_isqrt_exhaustive.cpp LIBS wf::model LABELS slow)
wf_add_gtest(NAME test_model_record SOURCES test_model_record.cpp LIBS wf::model LABELS unit)
wf_add_gtest(NAME test_model_blocks SOURCES test_model_blocks.cpp LIBS wf::model LABELS unit)
wf_add_gtest(NAME test_model_ahrs SOURCES test_model_ahrs.cpp LIBS wf::model LABELS unit)
if(TARGET wf_host_chip_driver)
  wf_add_gtest(NAME test_model_golden_traces SOURCES test_model_golden_traces.cpp
    LIBS wf::host_chip_driver wf::golden_io LABELS unit)
  wf_add_gtest(NAME test_model_fixed_vs_float SOURCES test_model_fixed_vs_float.cpp
    LIBS wf::host_chip_driver wf::golden_io LABELS unit)
  wf_add_gtest(NAME test_model_magnetic_rejection SOURCES test_model_magnetic_rejection.cpp
    LIBS wf::host_chip_driver wf::golden_world LABELS unit)
  wf_add_gtest(NAME test_model_fixed_vs_float_exam SOURCES test_model_fixed_vs_float_exam.cpp
    LIBS wf::host_chip_driver wf::golden_io LABELS slow TIMEOUT 3600)
  wf_add_bench(NAME bench_model SOURCES ${PROJECT_SOURCE_DIR}/tests/bench/bench_model.cpp
    LIBS wf::host_chip_driver)
endif()
