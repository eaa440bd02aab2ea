# host/link: the host end of the belt link (stream decoding/encoding, serial ports, capture with a live
# localizer from the localizer registry, replay sessions) used by `wcefuse capture` / `wcefuse replay`.
add_library(wf_host_link STATIC stream_codec.cpp serial_port.cpp capture.cpp)
wf_warnings(wf_host_link)
target_include_directories(wf_host_link PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_host_link PUBLIC wf_fw_protocol wf_fw_hal wf::golden_core wf::golden_localize
                      PRIVATE wf_golden_io fmt::fmt nlohmann_json::nlohmann_json)
wf_cli_uses(wf_host_link)
