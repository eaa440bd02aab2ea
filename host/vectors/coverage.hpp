#pragma once
// Coverage line of a vector set: which sticky status bits and live flags (status.def) the compared
// output records of the set show at least once, so a set's reach is stated next to its vectors.
#include "host/vectors/pin_vectors.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace wf::host {

/// Status bits and live flags seen in the compared records of a vector set.
struct StatusCoverage {
  std::vector<std::string> sticky_seen;    ///< sticky bits set in some record's status
  std::vector<std::string> sticky_missed;  ///< sticky bits never set
  std::vector<std::string> live_seen;      ///< live flags set in some record's flags
  std::vector<std::string> live_missed;    ///< live flags never set
};

/// Coverage of the output records a vector script compares (its Sample steps).
StatusCoverage status_coverage(const std::vector<VectorStep>& script);

/// One line: "status bits k/n (missed: ...), live flags k/n (missed: ...)".
std::string coverage_line(const StatusCoverage& c);

}  // namespace wf::host
