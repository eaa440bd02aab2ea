# host/vectors: pin-level test vectors of rtl/wf_chip.sv from a chip trace (hex for $readmemh benches,
# STIL 1.0 for testers, a manifest with hashes); `wcefuse vectors` is its command-line front.
wf_library(wf_host_vectors STATIC ALIAS wf::host_vectors
  SOURCES pin_vectors.cpp vector_files.cpp coverage.cpp model_script.cpp
  PUBLIC wf::model wf::golden_io
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
