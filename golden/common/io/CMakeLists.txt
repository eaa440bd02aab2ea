# golden/common/io: readers and writers of every file of a run directory (docs/files.md).
wf_library(wf_golden_io STATIC ALIAS wf::golden_io
  SOURCES atomic_file.cpp belt_csv.cpp capsule_csv.cpp detail/csv_reader.cpp detail/csv_writer.cpp
          detail/sha256_compress.cpp format_error.cpp limits.cpp run_dir.cpp sha256.cpp track_csv.cpp truth_csv.cpp
  PUBLIC wf::golden_core
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(wf_golden_io PRIVATE WF_IO_VERSION="${PROJECT_VERSION}")
