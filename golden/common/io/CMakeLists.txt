# golden/common/io: readers and writers of every file of a run directory (docs/files.md).
add_library(wf_golden_io STATIC
  atomic_file.cpp
  belt_csv.cpp
  capsule_csv.cpp
  detail/csv_reader.cpp
  detail/csv_writer.cpp
  detail/sha256_compress.cpp
  format_error.cpp
  limits.cpp
  run_dir.cpp
  sha256.cpp
  track_csv.cpp
  truth_csv.cpp)
add_library(wf::golden_io ALIAS wf_golden_io)
wf_warnings(wf_golden_io)
target_include_directories(wf_golden_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_io PUBLIC wf::golden_core PRIVATE fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(wf_golden_io PRIVATE WF_IO_VERSION="${PROJECT_VERSION}")
wf_cli_uses(wf_golden_io)
