# tests/config: loading golden/common/config/thesis.toml and overrides.
wf_add_gtest(NAME test_config SOURCES test_config.cpp LIBS wf_golden_config LABELS unit)
