# tests/firmware: protocol, firmware over fake HALs, host stream decoding, capture/replay over a pty.
wf_add_gtest(NAME test_fw_protocol SOURCES test_fw_protocol.cpp LIBS wf_fw_protocol LABELS unit)
wf_add_gtest(NAME test_fw_firmware SOURCES test_fw_firmware.cpp
             LIBS wf_fw_capsule wf_fw_belt wf_fw_sim wf_host_link LABELS unit)
if(TARGET wf_fw_simavr)
  wf_add_gtest(NAME test_fw_simavr SOURCES test_fw_simavr.cpp LIBS wf_fw_simavr LABELS unit)
endif()
wf_add_gtest(NAME test_fw_capture SOURCES test_fw_capture.cpp LIBS wf_host_link wf_golden_io wf_golden_method1 fmt::fmt util LABELS unit)
wf_add_gtest(NAME test_fw_rf_chain SOURCES test_fw_rf_chain.cpp
             LIBS wf_fw_capsule wf_fw_belt wf_fw_sim wf_host_link wf::golden_world LABELS unit)
