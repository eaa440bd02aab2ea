# tests/firmware: protocol, firmware over fake HALs, host stream decoding, capture/replay over a pty.
wf_add_gtest(NAME test_fw_protocol SOURCES test_fw_protocol.cpp LIBS wf_fw_protocol LABELS unit)
