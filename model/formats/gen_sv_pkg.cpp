// wf_gen_formats OUT.sv: writes the SystemVerilog format package; leaves the file untouched when its
// content is already current (so parallel build trees do not fight over it).
#include "model/formats/sv_package.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: wf_gen_formats OUT.sv\n";
    return 2;
  }
  const std::string text = wf::model::sv_package_text();
  {
    std::ifstream in(argv[1]);
    std::stringstream old;
    old << in.rdbuf();
    if (in && old.str() == text) return 0;
  }
  std::ofstream out(argv[1]);
  out << text;
  if (!out) {
    std::cerr << "wf_gen_formats: cannot write " << argv[1] << "\n";
    return 1;
  }
  return 0;
}
