// Status coverage of a vector set from the trace records it compares.
#include "host/vectors/coverage.hpp"

#include "model/formats/formats.hpp"

#include <cstdint>

namespace wf::host {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

}  // namespace

StatusCoverage status_coverage(const std::vector<VectorStep>& script) {
  std::int64_t status = 0;
  std::int64_t flags = 0;
  for (const VectorStep& st : script) {
    if (st.kind != VectorStep::Kind::kSample) continue;
    status |= st.record.out.status;
    flags |= st.record.out.flags;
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
