// wf_gen_formats OUT.sv [OUT.md]: writes the SystemVerilog format package (and, when given, the generated
// docs table of the chip's SPI record layout); leaves a file untouched when its content is already
// current (so parallel build trees do not fight over it). A changed file is written to a temporary beside
// it and renamed over it only when complete, so a failed or killed build never leaves a half-written
// package (model/ may use the standard library only, hence this small local writer rather than
// golden's atomic writer; docs/files.md, "How files are written").
#include "model/formats/sv_package.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <system_error>

namespace {

/// Writes text to path unless the file already holds it; false (with a message) when it cannot be written.
bool write_if_changed(const char* path, const std::string& text) {
  {
    std::ifstream in(path, std::ios::binary);
    std::stringstream old;
    old << in.rdbuf();
    if (in && old.str() == text) return true;
  }
  // Unique per process: two build trees regenerating the same file never share a temporary.
  const std::filesystem::path target(path);
  const std::filesystem::path temp =
      target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::cerr << "wf_gen_formats: cannot write " << temp.string() << " (" << path << " left as it was)\n";
      std::error_code ec;
      std::filesystem::remove(temp, ec);
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, target, ec);
  if (ec) {
    std::cerr << "wf_gen_formats: cannot replace " << path << ": " << ec.message() << "\n";
    std::filesystem::remove(temp, ec);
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
