# tests/cli: the `wcefuse` command as the documentation shows it. Every subcommand listed by
# `wcefuse --help` must have a worked example in docs/ (a ```sh example block), and every example runs.
if(TARGET wcefuse)
  wf_add_gtest(NAME test_cli_doc_examples
    SOURCES test_doc_examples.cpp
    LABELS unit
    TIMEOUT 120)
  target_compile_definitions(test_cli_doc_examples PRIVATE
    WF_WCEFUSE_DIR="$<TARGET_FILE_DIR:wcefuse>" WF_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
  add_dependencies(test_cli_doc_examples wcefuse)

  # Damaged inputs for every subcommand that reads files, and SIGKILL while writing (docs/files.md).
  foreach(t robustness kill)
    wf_add_gtest(NAME test_cli_${t}
      SOURCES test_${t}.cpp
      LABELS unit
      TIMEOUT 300)
    target_compile_definitions(test_cli_${t} PRIVATE WF_WCEFUSE_DIR="$<TARGET_FILE_DIR:wcefuse>")
    add_dependencies(test_cli_${t} wcefuse)
  endforeach()
endif()
