#pragma once
// A trace: the register values and the chip I/O records of one run, written as CSV (for people and
// scripts) or hex (for $readmemh benches). Both carry the same header: key = value lines and one line
// per register with its raw value.
#include "model/formats/formats.hpp"
#include "model/record/chip_record.hpp"

#include <array>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace wf::model {

/// Registers plus records of one run, with free-form provenance (scenario, model version ...).
struct Trace {
  std::vector<std::pair<std::string, std::string>> meta;  ///< key = value provenance lines
  std::array<std::int64_t, kRegCount> regs{};             ///< raw register values used for the run
  std::vector<ChipRecord> records;                        ///< one per sample
};

/// Bad trace input: `line` (1-based) and the reason; what() is "line N: reason".
struct TraceError : std::runtime_error {
  TraceError(int line_number, const std::string& why)
      : std::runtime_error("line " + std::to_string(line_number) + ": " + why), line(line_number), reason(why) {}
  int line;            ///< 1-based line of the trace text (0: the trace as a whole)
  std::string reason;  ///< what is wrong, without the line
};

/// Writes CSV: '#' header lines, a column-name row (fields.def), one row of decimal raw values per record.
void write_trace_csv(std::ostream& os, const Trace& t);
/// Reads what write_trace_csv wrote; every register must have its header line. Throws TraceError.
Trace read_trace_csv(std::istream& is);
/// Writes hex: '//' header lines, then one line per record, each field as two's-complement hex of its
/// width (ceil(w/4) digits), fields separated by '_' so the line is one $readmemh word.
void write_trace_hex(std::ostream& os, const Trace& t);
/// Reads what write_trace_hex wrote; every register must have its header line. Throws TraceError.
Trace read_trace_hex(std::istream& is);

}  // namespace wf::model
