# tests/fusion: MagnetOFuse and the Method 2 localizers (golden/fusion).
wf_add_gtest(NAME test_fusion SOURCES test_fusion.cpp LIBS wf_golden_fusion LABELS unit)
