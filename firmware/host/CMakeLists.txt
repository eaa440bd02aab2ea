# firmware/host: the host end of the belt link (stream decoding/encoding, serial ports, live
# localizer hook, capture and replay sessions) used by `wcefuse capture` / `wcefuse replay`.
add_library(wf_fw_host STATIC stream_codec.cpp serial_port.cpp live_localizer.cpp capture.cpp)
wf_warnings(wf_fw_host)
target_include_directories(wf_fw_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_fw_host PUBLIC wf_fw_protocol wf_fw_hal wf::golden_core
                      PRIVATE wf_golden_io fmt::fmt nlohmann_json::nlohmann_json)
wf_cli_uses(wf_fw_host)
