# Each subfolder with a CMakeLists.txt is one part with one job; see docs/architecture.md, "Layers".

# wf_fw_c_warnings(target): the C twin of wf_warnings (its C++-only flags would warn on C sources).
function(wf_fw_c_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wcast-align -Wformat=2 -Wconversion -Wstrict-prototypes -Werror)
endfunction()

wf_add_present_subdirs()
