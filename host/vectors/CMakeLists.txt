# host/vectors: pin-level test vectors of rtl/wf_chip.sv from a chip trace (hex for $readmemh benches,
# STIL 1.0 for testers, a manifest with hashes); `wcefuse vectors` is its command-line front.
add_library(wf_host_vectors STATIC pin_vectors.cpp vector_files.cpp coverage.cpp model_script.cpp)
add_library(wf::host_vectors ALIAS wf_host_vectors)
wf_warnings(wf_host_vectors)
target_include_directories(wf_host_vectors PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_host_vectors PUBLIC wf::model wf::golden_io PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
wf_cli_uses(wf_host_vectors)
