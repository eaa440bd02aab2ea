# Each subfolder with a CMakeLists.txt is one part with one job; see docs/architecture.md, "Layers".
wf_add_present_subdirs()
