# cmake -DIN=thesis.toml -DOUT=thesis_toml.cpp -P embed_toml.cmake: the file's text as a C++ string.
file(READ ${IN} WF_TEXT)
file(WRITE ${OUT} "// Generated from golden/common/config/thesis.toml by embed_toml.cmake; do not edit.\n"
  "#include \"golden/common/config/load.hpp\"\n"
  "namespace wf::golden {\n"
  "std::string_view thesis_toml_text() {\n"
  "  static const char text[] = R\"wftoml(${WF_TEXT})wftoml\";\n"
  "  return {text, sizeof(text) - 1};\n"
  "}\n"
  "}  // namespace wf::golden\n")
