# firmware/capsule: capsule firmware logic over wf_hal (host build for tests; AVR build in firmware/avr).
add_library(wf_fw_capsule STATIC wf_capsule.c)
wf_fw_c_warnings(wf_fw_capsule)
target_link_libraries(wf_fw_capsule PUBLIC wf_fw_protocol wf_fw_hal)
set_target_properties(wf_fw_capsule PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
