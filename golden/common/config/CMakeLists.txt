# golden/common/config: typed configuration loaded from golden/common/config/thesis.toml (compiled in) and overrides.
set(WF_THESIS_TOML ${CMAKE_CURRENT_SOURCE_DIR}/thesis.toml)
set(WF_THESIS_TOML_CPP ${CMAKE_CURRENT_BINARY_DIR}/thesis_toml.cpp)
add_custom_command(
  OUTPUT ${WF_THESIS_TOML_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${WF_THESIS_TOML} -DOUT=${WF_THESIS_TOML_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_toml.cmake
  DEPENDS ${WF_THESIS_TOML} ${CMAKE_CURRENT_SOURCE_DIR}/embed_toml.cmake
  COMMENT "Embedding golden/common/config/thesis.toml")

wf_library(wf_golden_config STATIC ALIAS wf::golden_config
  SOURCES load.cpp ${WF_THESIS_TOML_CPP}
  PRIVATE tomlplusplus::tomlplusplus wf::golden_io)
