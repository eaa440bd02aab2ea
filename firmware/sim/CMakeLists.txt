# firmware/sim: register-level device models behind wf_hal (host tests; also linked into the simavr
# image), the table the simavr image replays, and the libsimavr harness that runs that image.
add_library(wf_fw_sim STATIC wf_sim_devices.c wf_sim_table.c)
wf_fw_c_warnings(wf_fw_sim)
target_link_libraries(wf_fw_sim PUBLIC wf_fw_protocol wf_fw_hal)
set_target_properties(wf_fw_sim PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

# The harness needs Debian's libsimavr-dev and libelf-dev; without them it is simply not built.
find_path(WF_SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr)
find_library(WF_SIMAVR_LIBRARY simavr)
find_library(WF_ELF_LIBRARY elf)
if(WF_SIMAVR_INCLUDE_DIR AND WF_SIMAVR_LIBRARY AND WF_ELF_LIBRARY)
  add_library(wf_fw_simavr STATIC simavr_belt.cpp)
  wf_warnings(wf_fw_simavr)
  target_include_directories(wf_fw_simavr SYSTEM PRIVATE ${WF_SIMAVR_INCLUDE_DIR})
  target_link_libraries(wf_fw_simavr PUBLIC wf_host_link wf_fw_sim wf_fw_capsule PRIVATE ${WF_SIMAVR_LIBRARY}
                        ${WF_ELF_LIBRARY})
  add_executable(wf_simavr_belt wf_simavr_belt.cpp)
  wf_warnings(wf_simavr_belt)
  target_link_libraries(wf_simavr_belt PRIVATE wf_fw_simavr wf_golden_io fmt::fmt)
  set(WF_HAVE_SIMAVR ON PARENT_SCOPE)
else()
  message(STATUS "libsimavr not found: wf_simavr_belt is not built (scripts/setup.sh installs it)")
endif()
