# firmware/sim: register-level device models behind wf_hal (host tests; also linked into the simavr image).
add_library(wf_fw_sim STATIC wf_sim_devices.c)
wf_fw_c_warnings(wf_fw_sim)
target_link_libraries(wf_fw_sim PUBLIC wf_fw_protocol wf_fw_hal)
set_target_properties(wf_fw_sim PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
