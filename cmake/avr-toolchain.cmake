# Cross toolchain for the ATmega32U4 firmware (Debian gcc-avr 5.4, avr-libc, binutils-avr).
# Used only by the separate project in firmware/avr; the host build never needs it.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR avr)
find_program(WF_AVR_GCC avr-gcc REQUIRED)
find_program(CMAKE_AR avr-ar REQUIRED)
find_program(CMAKE_RANLIB avr-ranlib REQUIRED)
find_program(WF_AVR_SIZE avr-size)
set(CMAKE_C_COMPILER ${WF_AVR_GCC})
# C++ only matters if a project including firmware/avr enables CXX: keep it on the same toolchain.
find_program(WF_AVR_GXX avr-g++)
if(WF_AVR_GXX)
  set(CMAKE_CXX_COMPILER ${WF_AVR_GXX})
endif()
# try_compile cannot link a bare-metal program without -mmcu; check the compiler with a static library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
