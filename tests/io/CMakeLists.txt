# tests/io: run-directory readers and writers (golden/common/io).
wf_add_gtest(NAME test_io
  SOURCES test_sha256.cpp test_belt_csv.cpp test_capsule_csv.cpp test_truth_track_csv.cpp
          test_run_dir.cpp test_malformed.cpp test_atomic_file.cpp
  LIBS wf::golden_io fmt::fmt nlohmann_json::nlohmann_json
  LABELS unit)
