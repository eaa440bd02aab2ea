// Status coverage of a vector set from the trace records it compares.
#include "host/vectors/coverage.hpp"

#include "model/formats/formats.hpp"

#include <algorithm>
#include <cstdint>

namespace wf::host {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

}  // namespace

StatusCoverage status_coverage(const model::Trace& trace, std::size_t samples) {
  std::int64_t status = 0;
  std::int64_t flags = 0;
  const std::size_t n = std::min(samples, trace.records.size());
  for (std::size_t i = 0; i < n; ++i) {
    status |= trace.records[i].out.status;
    flags |= trace.records[i].out.flags;
  }
  StatusCoverage c;
  for (const model::BitInfo& b : model::kBits) {
    const bool seen = (((b.sticky ? status : flags) >> b.bit) & 1) != 0;
    auto& list = b.sticky ? (seen ? c.sticky_seen : c.sticky_missed) : (seen ? c.live_seen : c.live_missed);
    list.emplace_back(b.name);
  }
  return c;
}

std::string coverage_line(const StatusCoverage& c) {
  const auto part = [](const char* what, const std::vector<std::string>& seen, const std::vector<std::string>& missed) {
    return std::string(what) + " " + std::to_string(seen.size()) + "/" + std::to_string(seen.size() + missed.size()) +
           (missed.empty() ? "" : " (missed: " + join(missed) + ")");
  };
  return part("status bits", c.sticky_seen, c.sticky_missed) + ", " + part("live flags", c.live_seen, c.live_missed);
}

}  // namespace wf::host
