# Each subfolder with a CMakeLists.txt is one part with one job; see DESIGN §3.
wf_add_present_subdirs()
