#pragma once
// Renders the SystemVerilog package rtl/wf_formats_pkg.sv from the format, register, status and record
// definitions, so the RTL refers to wf_formats_pkg::Name and cannot drift from the model.
#include <string>

namespace wf::model {

/// The full text of rtl/wf_formats_pkg.sv.
std::string sv_package_text();
/// The generated docs table of the chip's SPI commands, status byte and record layout (docs/chip-record.md).
std::string chip_record_markdown();

}  // namespace wf::model
