// Speed of vector generation (host/vectors, docs/chip-pins.md "Vector files"), in samples/s: the pin
// states alone (a sink that only counts) and the whole file set written to a temporary directory (hex,
// STIL, hashes, manifest). The trace is golden/traces/corners.csv's records cycled to the needed length.
#include "host/chip_driver/run_trace.hpp"
#include "host/vectors/pin_vectors.hpp"
#include "host/vectors/vector_files.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

/// A trace of n samples from the corners trace's records.
wf::model::Trace bench_trace(std::size_t n) {
  const wf::model::Trace src = wf::host::read_trace_file("golden/traces/corners.csv");
  wf::model::Trace t = src;
  t.records.clear();
  for (std::size_t i = 0; i < n; ++i) t.records.push_back(src.records[i % src.records.size()]);
  return t;
}

/// Counts cycles only.
class NullSink : public wf::host::CycleSink {
 public:
  void cycles(const wf::host::PinCycle& c, std::size_t n) override {
    total += n;
    benchmark::DoNotOptimize(c);
  }
  void spi_bit(const wf::host::SpiBit& b, const wf::host::VectorSettings&) override {
    ++bits;
    benchmark::DoNotOptimize(b);
  }
  std::size_t total = 0;  ///< cycles outside bits
  std::size_t bits = 0;   ///< SPI bits
};

void BM_GeneratePinStates(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const wf::model::Trace t = bench_trace(n);
  const wf::host::VectorSettings s;
  for (auto _ : state) {
    NullSink sink;
    benchmark::DoNotOptimize(wf::host::generate_vectors(wf::host::trace_script(t, s), s, sink));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_GeneratePinStates)->Arg(6000)->Unit(benchmark::kMillisecond);

void BM_WriteVectorFiles(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const wf::model::Trace t = bench_trace(n);
  const wf::host::VectorSettings s;
  const auto dir = std::filesystem::temp_directory_path() / "wf_bench_vectors";
  wf::host::VectorProvenance p;
  p.trace_path = "bench";
  for (auto _ : state) {
    wf::host::VectorFileWriter w(dir, s, p);
    w.finish(wf::host::generate_vectors(wf::host::trace_script(t, s), s, w));
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_WriteVectorFiles)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
