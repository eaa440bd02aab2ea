# firmware/avr: the ATmega32U4 cross build, its own CMake project (host-only dependencies of the top
# level are not needed). Configure with the avr preset in this folder:
#   cmake --preset avr && cmake --build --preset avr   (from the repository root)
# Outputs build-avr/bin/wf_capsule.elf, wf_belt.elf (hardware) and wf_belt_sim.elf (simavr).
cmake_minimum_required(VERSION 3.25)
if(NOT CMAKE_TOOLCHAIN_FILE)
  set(CMAKE_TOOLCHAIN_FILE ${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/avr-toolchain.cmake)
endif()
project(wcefuse_avr LANGUAGES C)

get_filename_component(WF_REPO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

set(WF_AVR_MCU atmega32u4 CACHE STRING "AVR part")
set(WF_AVR_F_CPU 16000000UL CACHE STRING "CPU clock, Hz")

set(WF_FW ${WF_REPO_ROOT}/firmware)
set(WF_PROTOCOL_SOURCES ${WF_FW}/protocol/wf_crc16.c ${WF_FW}/protocol/wf_cobs.c
                        ${WF_FW}/protocol/wf_link.c ${WF_FW}/protocol/wf_frames.c)

# wf_avr_image(name sources...): one -Os ELF for the part, with a map file and a size report target.
function(wf_avr_image name)
  add_executable(${name} ${ARGN} ${WF_FW}/avr/wf_avr_hal.c ${WF_PROTOCOL_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_include_directories(${name} PRIVATE ${WF_REPO_ROOT})
  target_compile_definitions(${name} PRIVATE F_CPU=${WF_AVR_F_CPU})
  target_compile_options(${name} PRIVATE -mmcu=${WF_AVR_MCU} -Os -g -fstack-usage -ffunction-sections -fdata-sections
    -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Werror)
  target_link_options(${name} PRIVATE -mmcu=${WF_AVR_MCU} -Wl,--gc-sections
    -Wl,-Map=${CMAKE_BINARY_DIR}/bin/${name}.map)
endfunction()

wf_avr_image(wf_capsule ${WF_FW}/avr/main_image.c ${WF_FW}/capsule/wf_capsule.c)
target_compile_definitions(wf_capsule PRIVATE WF_IMAGE_CAPSULE=1)
wf_avr_image(wf_belt ${WF_FW}/avr/main_image.c ${WF_FW}/belt/wf_belt.c)
target_compile_definitions(wf_belt PRIVATE WF_IMAGE_BELT=1)
wf_avr_image(wf_belt_sim ${WF_FW}/avr/main_belt_sim.c ${WF_FW}/belt/wf_belt.c ${WF_FW}/capsule/wf_capsule.c
             ${WF_FW}/sim/wf_sim_devices.c ${WF_FW}/sim/wf_sim_table.c)
