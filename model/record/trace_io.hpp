#pragma once
// A trace: the register values and the chip I/O records of one run, written as CSV (for people and
// scripts) or hex (for $readmemh benches). Both carry the same header: key = value lines and one line
// per register with its raw value.
#include "model/formats/formats.hpp"
#include "model/record/chip_record.hpp"

#include <array>
#include <iosfwd>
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

/// Writes CSV: '#' header lines, a column-name row (fields.def), one row of decimal raw values per record.
void write_trace_csv(std::ostream& os, const Trace& t);
/// Reads what write_trace_csv wrote; throws std::runtime_error naming the line on bad input.
Trace read_trace_csv(std::istream& is);
/// Writes hex: '//' header lines, then one line per record, each field as two's-complement hex of its
/// width (ceil(w/4) digits), fields separated by '_' so the line is one $readmemh word.
void write_trace_hex(std::ostream& os, const Trace& t);
/// Reads what write_trace_hex wrote; throws std::runtime_error naming the line on bad input.
Trace read_trace_hex(std::istream& is);

}  // namespace wf::model
