# host/system: the timed SystemC model of the whole system around the chip (docs/system.md). SystemC is
# a private dependency: system_model.hpp does not include it, so users compile without its C++17 switch
# (but link libsystemc, whose main() needs an sc_main; see cli/cmd_system.cpp).
add_library(wf_host_system STATIC system_model.cpp world.cpp)
add_library(wf::host_system ALIAS wf_host_system)
wf_warnings(wf_host_system)
target_include_directories(wf_host_system PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_host_system PUBLIC wf::host_chip_driver PRIVATE wf::systemc wf_golden_world)
wf_cli_uses(wf_host_system)
