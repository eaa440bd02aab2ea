# wf_add_present_subdirs(): add every immediate subfolder that has a CMakeLists.txt, in sorted order,
# so each part of the tree owns its own build file and no shared list has to be edited to add one.
# A subfolder whose CMakeLists.txt declares its own project() is a separate build (e.g. the AVR
# cross build in firmware/avr) and is skipped.
function(wf_add_present_subdirs)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child IN LISTS children)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt own_project REGEX "^[ \t]*project[ \t]*\\(")
      if(NOT own_project)
        add_subdirectory(${child})
      endif()
    endif()
  endforeach()
endfunction()

# wf_cli_uses(target ...): the `wcefuse` tool links these libraries.
function(wf_cli_uses)
  set_property(GLOBAL APPEND PROPERTY WF_CLI_LIBS ${ARGN})
endfunction()
