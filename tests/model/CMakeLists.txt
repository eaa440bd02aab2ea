# tests/model: the bit-accurate datapath model (formats, nonlinear steps, record, blocks) and its bench.
wf_add_gtest(NAME test_model_formats SOURCES test_model_formats.cpp LIBS wf::model LABELS unit)
wf_add_gtest(NAME test_model_normalize SOURCES test_model_normalize.cpp LIBS wf::model LABELS unit)
wf_add_gtest(NAME test_model_isqrt_exhaustive SOURCES test_model_isqrt_exhaustive.cpp LIBS wf::model LABELS slow)
wf_add_gtest(NAME test_model_record SOURCES test_model_record.cpp LIBS wf::model LABELS unit)
wf_add_gtest(NAME test_model_blocks SOURCES test_model_blocks.cpp LIBS wf::model LABELS unit)
wf_add_gtest(NAME test_model_ahrs SOURCES test_model_ahrs.cpp LIBS wf::model LABELS unit)
