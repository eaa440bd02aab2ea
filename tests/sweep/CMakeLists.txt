# tests/sweep: a word-length sweep point's formats (host/sweep): overrides read strictly, the format rules
# enforced with the rule named, and the formats-set file the build compiles.
wf_add_gtest(NAME test_sweep_formats_point SOURCES test_formats_point.cpp LIBS wf::host_sweep LABELS unit)
