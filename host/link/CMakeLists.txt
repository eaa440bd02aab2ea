# host/link: the host end of the belt link (stream decoding/encoding, serial ports, capture with a live
# localizer from the localizer registry, replay sessions) used by `wcefuse capture` / `wcefuse replay`.
wf_library(wf_host_link STATIC
  SOURCES stream_codec.cpp serial_port.cpp capture.cpp
  PUBLIC wf_fw_protocol wf_fw_hal wf::golden_core wf::golden_localize
  PRIVATE wf_golden_io fmt::fmt nlohmann_json::nlohmann_json)
