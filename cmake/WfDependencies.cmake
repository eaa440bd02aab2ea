# Every third-party dependency, found once. All come from Debian packages (scripts/setup.sh).
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)

# toml++ ships a CMake config on Debian bookworm; fall back to the header if not.
find_package(tomlplusplus QUIET)
if(NOT TARGET tomlplusplus::tomlplusplus)
  find_path(TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)
  add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
  target_include_directories(tomlplusplus::tomlplusplus INTERFACE ${TOMLPP_INCLUDE_DIR})
endif()

# SystemC 2.3.4 from Debian has no CMake config. Debian's build is C++17: every TU that includes
# systemc.h needs SC_CPLUSPLUS=201703L or it will not link against libsystemc.
find_path(SYSTEMC_INCLUDE_DIR systemc.h PATH_SUFFIXES systemc)
find_library(SYSTEMC_LIBRARY systemc)
if(SYSTEMC_INCLUDE_DIR AND SYSTEMC_LIBRARY)
  add_library(wf::systemc INTERFACE IMPORTED)
  target_include_directories(wf::systemc SYSTEM INTERFACE ${SYSTEMC_INCLUDE_DIR})
  target_link_libraries(wf::systemc INTERFACE ${SYSTEMC_LIBRARY} Threads::Threads)
  target_compile_definitions(wf::systemc INTERFACE SC_CPLUSPLUS=201703L SC_INCLUDE_FX)
  set(WF_HAVE_SYSTEMC ON)
else()
  message(FATAL_ERROR "SystemC not found: run scripts/setup.sh (libsystemc-dev)")
endif()

# Verilator builds the RTL into the co-simulation, `--arith rtl` and `wcefuse system --arith rtl`.
# WF_WITH_VERILATOR: AUTO uses it when found, ON requires it, OFF builds without it (the tool then says
# what is missing when asked for the RTL; scripts/checks/20-no-verilator.sh builds it so).
set(WF_WITH_VERILATOR AUTO CACHE STRING "Build the verilated RTL: AUTO (when found), ON (required) or OFF")
set_property(CACHE WF_WITH_VERILATOR PROPERTY STRINGS AUTO ON OFF)
if(WF_WITH_VERILATOR STREQUAL "OFF")
  set(verilator_FOUND FALSE)
  message(STATUS "WF_WITH_VERILATOR=OFF: no verilated RTL (cosim, --arith rtl and system --arith rtl unavailable)")
elseif(WF_WITH_VERILATOR STREQUAL "ON")
  find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
else()
  find_package(verilator HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
endif()
