# firmware/protocol: wire formats shared by the firmware (AVR) and the host, plain C11.
add_library(wf_fw_protocol STATIC wf_crc16.c wf_cobs.c wf_link.c wf_frames.c)
wf_fw_c_warnings(wf_fw_protocol)
target_include_directories(wf_fw_protocol PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(wf_fw_protocol PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
