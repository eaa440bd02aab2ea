# firmware/hal: the hardware-abstraction interface and the parts' register maps (headers only).
add_library(wf_fw_hal INTERFACE)
target_include_directories(wf_fw_hal INTERFACE ${PROJECT_SOURCE_DIR})
