#pragma once
// The console reporter of the benchmarks that print ratios of rates measured in the same run: it
// remembers every benchmark's items_per_second (google-benchmark computes it from CPU time) by name.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace wf::bench {

/// Console output plus the items/s of every run, for ratios printed after the run.
class RateReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      const auto it = r.counters.find("items_per_second");
      if (it != r.counters.end()) rate[r.benchmark_name()] = it->second;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> rate;  ///< benchmark name -> items per second
};

}  // namespace wf::bench
