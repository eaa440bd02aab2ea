# cli/: the `wcefuse` command. Every cli/cmd_*.cpp registers one subcommand (cli/command.hpp).
# Libraries the tool needs announce themselves with wf_cli_uses(<target>) (cmake/WfSubdirs.cmake).
file(GLOB WF_CLI_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(wcefuse main.cpp command.cpp localizers.cpp run_input.cpp trace_input.cpp ${WF_CLI_COMMAND_SOURCES})
wf_warnings(wcefuse)
target_include_directories(wcefuse PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(wcefuse PRIVATE WF_VERSION="${PROJECT_VERSION}" WF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
get_property(WF_CLI_LIBS GLOBAL PROPERTY WF_CLI_LIBS)
target_link_libraries(wcefuse PRIVATE CLI11::CLI11 fmt::fmt ${WF_CLI_LIBS})
# The verilated chip is optional (WF_WITH_VERILATOR, cmake/WfDependencies.cmake): without it the RTL
# commands say what is missing (cli/rtl_available.hpp).
if(TARGET wf_tb_cosim)
  target_compile_definitions(wcefuse PRIVATE WF_HAVE_RTL=1)
else()
  target_compile_definitions(wcefuse PRIVATE WF_HAVE_RTL=0)
endif()
