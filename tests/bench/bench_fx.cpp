// Benchmark of the fx fixed-point type: the magnetometer calibration step y = M x + b (3x3 matrix times
// vector plus bias), cast after every operation, in double, fx::fixed and SystemC sc_fixed with the same
// formats. Prints fx's speed relative to sc_fixed and to double measured in the same run (stderr, and
// as counters on the sc_fixed entry). Ratios are of CPU time per iteration.
#include <benchmark/benchmark.h>
#include <systemc.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "model/fx/fx.hpp"

namespace {

namespace fx = wf::fx;

/// Samples processed per benchmark iteration.
constexpr int n_samples = 256;

// Formats of the kernel, the same in fx and in sc_fixed.
/// fx::fixed formats.
struct FxFormats {
  using In = fx::sfixed<18, 4, fx::RND, fx::SAT>;        ///< magnetometer reading
  using Coef = fx::sfixed<18, 2, fx::RND, fx::SAT>;      ///< calibration matrix entry
  using Bias = fx::sfixed<18, 4, fx::RND, fx::SAT>;      ///< hard-iron bias
  using Prod = fx::sfixed<24, 6, fx::RND, fx::SAT>;      ///< one product M_ij x_j
  using Acc = fx::sfixed<26, 8, fx::RND, fx::SAT>;       ///< running sum
  using Out = fx::sfixed<20, 6, fx::RND_CONV, fx::SAT>;  ///< calibrated output
};
/// SystemC sc_fixed formats.
struct ScFormats {
  using In = sc_dt::sc_fixed<18, 4, sc_dt::SC_RND, sc_dt::SC_SAT>;
  using Coef = sc_dt::sc_fixed<18, 2, sc_dt::SC_RND, sc_dt::SC_SAT>;
  using Bias = sc_dt::sc_fixed<18, 4, sc_dt::SC_RND, sc_dt::SC_SAT>;
  using Prod = sc_dt::sc_fixed<24, 6, sc_dt::SC_RND, sc_dt::SC_SAT>;
  using Acc = sc_dt::sc_fixed<26, 8, sc_dt::SC_RND, sc_dt::SC_SAT>;
  using Out = sc_dt::sc_fixed<20, 6, sc_dt::SC_RND_CONV, sc_dt::SC_SAT>;
};

/// Shared random inputs: a near-identity soft-iron matrix, a bias and n_samples readings.
struct Inputs {
  std::array<std::array<double, 3>, 3> m{};
  std::array<double, 3> b{};
  std::vector<std::array<double, 3>> x;
  Inputs() {
    std::mt19937_64 rng(1234);
    std::uniform_real_distribution<double> off(-0.2, 0.2);
    std::uniform_real_distribution<double> field(-6.0, 6.0);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m[i][j] = (i == j ? 1.0 : 0.0) + off(rng);
      b[i] = off(rng) * 10;
    }
    x.resize(n_samples);
    for (auto& v : x)
      for (double& c : v) c = field(rng);
  }
};

const Inputs& inputs() {
  static const Inputs in;
  return in;
}

void bm_double(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<std::array<double, 3>> y(n_samples);
  for (auto _ : state) {
    for (int k = 0; k < n_samples; ++k) {
      const auto& x = in.x[k];
      for (int i = 0; i < 3; ++i) {
        double acc = in.m[i][0] * x[0];
        acc = acc + in.m[i][1] * x[1];
        acc = acc + in.m[i][2] * x[2];
        y[k][i] = acc + in.b[i];
      }
    }
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_samples);
}

/// The benchmark's inputs in the formats of F (FxFormats or ScFormats), and the kernel in them.
template <class F>
struct Operands {
  std::array<std::array<typename F::Coef, 3>, 3> m;
  std::array<typename F::Bias, 3> b;
  std::vector<std::array<typename F::In, 3>> x;
  explicit Operands(const Inputs& in) : x(n_samples) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m[i][j] = typename F::Coef(in.m[i][j]);
      b[i] = typename F::Bias(in.b[i]);
    }
    for (int k = 0; k < n_samples; ++k)
      for (int j = 0; j < 3; ++j) x[k][j] = typename F::In(in.x[k][j]);
  }
  /// Output i of sample k: row i of M times x_k plus b_i, cast after every operation.
  typename F::Out y(int k, int i) const {
    typename F::Acc acc = typename F::Prod(m[i][0] * x[k][0]);
    acc = acc + typename F::Prod(m[i][1] * x[k][1]);
    acc = acc + typename F::Prod(m[i][2] * x[k][2]);
    return acc + b[i];
  }
};

/// The kernel in fx (FxFormats) or sc_fixed (ScFormats).
template <class F>
void bm_fixed(benchmark::State& state) {
  const Operands<F> op(inputs());
  std::vector<std::array<typename F::Out, 3>> y(n_samples);
  for (auto _ : state) {
    for (int k = 0; k < n_samples; ++k) {
      for (int i = 0; i < 3; ++i) y[k][i] = op.y(k, i);
    }
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_samples);
}

/// Checks once that fx and sc_fixed compute the same bits on the benchmark's data (else the
/// comparison would be meaningless).
bool same_results() {
  const Operands<FxFormats> f(inputs());
  const Operands<ScFormats> sc(inputs());
  for (int k = 0; k < n_samples; ++k) {
    for (int i = 0; i < 3; ++i) {
      if (f.y(k, i).to_double() != sc.y(k, i).to_double()) return false;
    }
  }
  return true;
}

/// Forwards to the normal display reporter, remembers each variant's time per iteration, adds the
/// ratios as counters to the last variant's entry and prints a summary to stderr.
class RatioReporter : public benchmark::BenchmarkReporter {
 public:
  explicit RatioReporter(std::unique_ptr<benchmark::BenchmarkReporter> inner) : inner_(std::move(inner)) {}
  bool ReportContext(const Context& ctx) override { return inner_->ReportContext(ctx); }
  void ReportRuns(const std::vector<Run>& runs) override {
    std::vector<Run> out = runs;
    for (Run& r : out) {
      if (r.run_type != Run::RT_Iteration || r.iterations == 0) continue;
      const std::string name = r.benchmark_name();
      const std::string variant = name.substr(name.rfind('/') + 1);
      // CPU time, not wall time: the kernel is single-threaded, and on a shared machine wall time
      // mostly measures the other processes.
      seconds_[variant] = r.cpu_accumulated_time / static_cast<double>(r.iterations);
      if (variant == "sc_fixed" && have_all()) {
        r.counters["fx_speedup_vs_sc_fixed"] = benchmark::Counter(ratio("sc_fixed", "fx"));
        r.counters["fx_slowdown_vs_double"] = benchmark::Counter(ratio("fx", "double"));
      }
    }
    inner_->ReportRuns(out);
  }
  void Finalize() override {
    inner_->Finalize();
    if (have_all()) {
      std::fprintf(stderr, "bench_fx summary: fx is %.1fx faster than sc_fixed (goal >= 50x), %.2fx the time of double (goal <= 2x)\n",
                   ratio("sc_fixed", "fx"), ratio("fx", "double"));
    }
  }

 private:
  bool have_all() const { return seconds_.count("double") && seconds_.count("fx") && seconds_.count("sc_fixed"); }
  double ratio(const std::string& num, const std::string& den) const { return seconds_.at(num) / seconds_.at(den); }
  std::unique_ptr<benchmark::BenchmarkReporter> inner_;
  std::map<std::string, double> seconds_;
};

}  // namespace

extern "C" int sc_main(int argc, char** argv) {
  bool json = false;
  for (int a = 1; a < argc; ++a) json = json || std::strcmp(argv[a], "--benchmark_format=json") == 0;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!same_results()) {
    std::fprintf(stderr, "bench_fx: fx and sc_fixed disagree on the benchmark data\n");
    return 1;
  }
  benchmark::RegisterBenchmark("magcal_3x3/double", bm_double);
  benchmark::RegisterBenchmark("magcal_3x3/fx", bm_fixed<FxFormats>);
  benchmark::RegisterBenchmark("magcal_3x3/sc_fixed", bm_fixed<ScFormats>);
  std::unique_ptr<benchmark::BenchmarkReporter> inner;
  if (json) {
    inner = std::make_unique<benchmark::JSONReporter>();
  } else {
    inner = std::make_unique<benchmark::ConsoleReporter>();
  }
  RatioReporter reporter(std::move(inner));
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
