#pragma once
// Coverage line of a vector set: which sticky status bits and live flags (status.def) the compared
// output records of the set show at least once, so a set's reach is stated next to its vectors.
#include "model/record/trace_io.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace wf::host {

/// Status bits and live flags seen in the first `samples` records of a trace.
struct StatusCoverage {
  std::vector<std::string> sticky_seen;    ///< sticky bits set in some record's status
  std::vector<std::string> sticky_missed;  ///< sticky bits never set
  std::vector<std::string> live_seen;      ///< live flags set in some record's flags
  std::vector<std::string> live_missed;    ///< live flags never set
};

/// Coverage of the records the vectors compare.
StatusCoverage status_coverage(const model::Trace& trace, std::size_t samples);

/// One line: "status bits k/n (missed: ...), live flags k/n (missed: ...)".
std::string coverage_line(const StatusCoverage& c);

}  // namespace wf::host
