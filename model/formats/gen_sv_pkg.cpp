// wf_gen_formats OUT.sv [OUT.md]: writes the SystemVerilog format package (and, when given, the generated
// docs table of the chip's SPI record layout); leaves a file untouched when its content is already
// current (so parallel build trees do not fight over it).
#include "model/formats/sv_package.hpp"

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

/// Writes text to path unless the file already holds it; false when it cannot be written.
bool write_if_changed(const char* path, const std::string& text) {
  {
    std::ifstream in(path);
    std::stringstream old;
    old << in.rdbuf();
    if (in && old.str() == text) return true;
  }
  std::ofstream out(path);
  out << text;
  if (!out) {
    std::cerr << "wf_gen_formats: cannot write " << path << "\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::cerr << "usage: wf_gen_formats OUT.sv [OUT.md]\n";
    return 2;
  }
  if (!write_if_changed(argv[1], wf::model::sv_package_text())) return 1;
  if (argc == 3 && !write_if_changed(argv[2], wf::model::chip_record_markdown())) return 1;
  return 0;
}
