#pragma once
// The console reporter of the benchmarks that print ratios of rates measured in the same run: it
// remembers every benchmark's items_per_second (google-benchmark computes it from CPU time) by name.
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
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

/// A benchmark program's main: runs the benchmarks, then, when every benchmark in `names` reported a rate,
/// calls `report` with those rates (items/s, in the order of `names`) to print the ratios.
template <std::size_t N, class Report>
int run_and_report_rates(int argc, char** argv, const std::array<const char*, N>& names, Report report) {
  benchmark::Initialize(&argc, argv);
  RateReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::array<double, N> rates{};
  bool all = true;
  for (std::size_t i = 0; i < N; ++i) {
    const auto it = reporter.rate.find(names[i]);
    all = all && it != reporter.rate.end();
    if (it != reporter.rate.end()) rates[i] = it->second;
  }
  if (all) report(rates);
  benchmark::Shutdown();
  return 0;
}

}  // namespace wf::bench
