# host/system: the timed SystemC model of the whole system around the chip (docs/system.md). SystemC is
# a private dependency: system_model.hpp does not include it, so users compile without its C++17 switch
# (but link libsystemc, whose main() needs an sc_main; see cli/cmd_system.cpp).
wf_library(wf_host_system STATIC ALIAS wf::host_system
  SOURCES system_model.cpp world.cpp
  PUBLIC wf::host_chip_driver
  PRIVATE wf::systemc wf_golden_world)
