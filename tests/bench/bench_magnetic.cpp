// Speed of the host magnetic solver (goals: docs/magnetic.md): LM warm-start fix, PSO 150 x 150, a whole long
// track. The scipy baseline (scripts/baseline_scipy_lm.py) is run on the same residuals and data from
// BM_LmWarmStartFix's problem set; its per-fix time is read back to print the ratio.
#include "golden/algorithms/magnetic/lm.hpp"
#include "golden/algorithms/magnetic/problem.hpp"
#include "golden/algorithms/magnetic/pso.hpp"
#include "golden/algorithms/magnetic/settings.hpp"
#include "golden/algorithms/magnetic/tracker.hpp"
#include "tests/magnetic/synthetic.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace mag = wf::golden::magnetic;
using wf::golden::BeltSample;
using wf::golden::Vec3;

namespace {

constexpr int kProblemSet = 200;  // distinct fixes cycled through by the per-fix benchmarks

// A set of noise-free problems with warm starts 1 mm / ~1 deg from the truth (the next fix of a capsule
// that moved 1 mm in 100 ms).
struct FixSet {
  std::vector<mag::MagnetPose> truth, start;
  std::vector<std::vector<Vec3>> meas;
};

const FixSet& fix_set() {
  static const FixSet set = [] {
    FixSet s;
    mag::SplitMix64 rng(42);
    const auto sensors = mag::thesis_sensor_positions_m();
    const double bt = mag::dipole_constant_Tm3(1.0);
    for (int i = 0; i < kProblemSet; ++i) {
      const mag::MagnetPose t = mag::testing::random_pose(rng, bt);
      mag::MagnetPose st = t;
      st.p_m += 0.001 * Vec3(2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1).normalized();
      st.h = (t.h + 0.02 * Vec3(2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1)).normalized();
      s.truth.push_back(t);
      s.start.push_back(st);
      s.meas.push_back(mag::testing::synth_fields(sensors, t));
    }
    return s;
  }();
  return set;
}

void BM_DipoleCost(benchmark::State& state) {
  const auto sensors = mag::thesis_sensor_positions_m();
  const FixSet& fs = fix_set();
  const mag::Problem p(sensors, fs.meas[0], std::vector<bool>(9, true), mag::PairMode::kAll);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& q = fs.start[i++ % fs.start.size()];
    benchmark::DoNotOptimize(p.cost(q.p_m, q.h, q.bt_Tm3));
  }
}
BENCHMARK(BM_DipoleCost);

void BM_LmWarmStartFix(benchmark::State& state) {
  const auto mode = state.range(0) == 0 ? mag::PairMode::kAll : mag::PairMode::kAdjacent;
  const auto sensors = mag::thesis_sensor_positions_m();
  const FixSet& fs = fix_set();
  const mag::LmSettings lm;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % fs.meas.size();
    const mag::Problem p(sensors, fs.meas[k], std::vector<bool>(9, true), mode);
    benchmark::DoNotOptimize(mag::run_lm(p, fs.start[k], lm, false));
  }
  state.SetLabel(mode == mag::PairMode::kAll ? "all pairs" : "adjacent pairs");
}
BENCHMARK(BM_LmWarmStartFix)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Pso150x150(benchmark::State& state) {
  const auto sensors = mag::thesis_sensor_positions_m();
  const FixSet& fs = fix_set();
  const mag::PsoSettings pso;  // thesis: 150 particles, 150 iterations
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % fs.meas.size();
    const mag::Problem p(sensors, fs.meas[k], std::vector<bool>(9, true), mag::PairMode::kAll);
    benchmark::DoNotOptimize(mag::run_pso(p, pso, state.range(0) != 0, 1e-7, k));
  }
  state.SetLabel(state.range(0) != 0 ? "strength profiled" : "strength fixed");
}
BENCHMARK(BM_Pso150x150)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// A synthetic track: the magnet circles over the belt at 1 cm/s, belt sampled every 20 ms, with sensor
// noise, so the LM does real work. `hours` of data through the full fix policy.
void BM_TrackPolicy(benchmark::State& state) {
  const double hours = static_cast<double>(state.range(0)) / 60.0;
  const auto settings = mag::thesis_magnetic_settings();
  const double dt = 0.02;
  const auto n = static_cast<std::size_t>(hours * 3600.0 / dt);
  std::vector<BeltSample> belt(n);
  mag::SplitMix64 rng(9);
  const double bt = mag::dipole_constant_Tm3(1.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double ang = t * 0.01 / 0.04;  // 1 cm/s on a 4 cm radius
    const mag::MagnetPose p{Vec3(0.05 + 0.04 * std::cos(ang), 0.05 + 0.04 * std::sin(ang), 0.06),
                            Vec3(-std::sin(ang), std::cos(ang), 0.1).normalized(), bt};
    belt[k].t_s = t;
    belt[k].b_T = mag::testing::synth_fields(settings.belt.sensor_positions_m, p);
    for (auto& b : belt[k].b_T) b += 0.3e-6 * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
  }
  std::size_t fixes = 0;
  mag::TrackerStats st;
  for (auto _ : state) {
    fixes = mag::localize_magnetic(belt, settings, nullptr, &st).size();
  }
  state.counters["fixes"] = static_cast<double>(fixes);
  state.counters["pso_runs"] = st.pso_runs;
  state.counters["lm_failures"] = st.lm_failures;
  state.SetLabel(std::to_string(state.range(0)) + " min of belt data");
}
BENCHMARK(BM_TrackPolicy)->Arg(10)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_TrackPolicy)->Arg(480)->Unit(benchmark::kSecond)->Iterations(1)->Name("BM_TrackPolicy_exam_8h");

// Median time of one LM warm-start fix over the problem set, us (each fix timed on its own).
double median_lm_fix_us(int repeats) {
  const auto sensors = mag::thesis_sensor_positions_m();
  const FixSet& fs = fix_set();
  const mag::LmSettings lm;
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r)
    for (std::size_t k = 0; k < fs.meas.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const mag::Problem p(sensors, fs.meas[k], std::vector<bool>(9, true), mag::PairMode::kAll);
      benchmark::DoNotOptimize(mag::run_lm(p, fs.start[k], lm, false));
      t.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
  std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(t.size() / 2), t.end());
  return t[t.size() / 2];
}

// Writes the problem set in the CSV layout scripts/baseline_scipy_lm.py reads.
void write_problems(const std::string& path) {
  const auto sensors = mag::thesis_sensor_positions_m();
  const FixSet& fs = fix_set();
  std::ofstream f(path);
  f.precision(17);
  for (std::size_t k = 0; k < fs.meas.size(); ++k) {
    f << sensors.size();
    for (const auto& s : sensors) f << ',' << s.x() << ',' << s.y() << ',' << s.z();
    for (const auto& m : fs.meas[k]) f << ',' << m.x() << ',' << m.y() << ',' << m.z();
    const auto& st = fs.start[k];
    const auto& tr = fs.truth[k];
    f << ',' << st.p_m.x() << ',' << st.p_m.y() << ',' << st.p_m.z() << ',' << st.h.x() << ',' << st.h.y() << ','
      << st.h.z() << ',' << st.bt_Tm3 << ',' << tr.p_m.x() << ',' << tr.p_m.y() << ',' << tr.p_m.z() << ','
      << tr.h.x() << ',' << tr.h.y() << ',' << tr.h.z() << '\n';
  }
}

// Runs the scipy baseline on `path`; returns its median us per fix, or a negative value if it failed.
double scipy_median_us(const std::string& path, const std::string& extra) {
  const std::string python = std::ifstream("/usr/bin/python3").good() ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " " + WF_SOURCE_DIR + "/scripts/baseline_scipy_lm.py " + path + " " + extra;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return -1.0;
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  if (pclose(pipe) != 0) return -1.0;
  const auto pos = out.find("\"median_us\": ");
  if (pos == std::string::npos) return -1.0;
  std::printf("scipy: %s", out.c_str());
  return std::atof(out.c_str() + pos + 13);
}

// Goal (docs/magnetic.md): LM warm-start fix >= 50x faster than scipy's least_squares(method='lm') on the same data.
void report_baseline_ratio() {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("wf_bench_magnetic_" + std::to_string(getpid()) + ".csv")).string();
  write_problems(path);
  const double ours = median_lm_fix_us(10);
  const double compact = scipy_median_us(path, "");
  const double pairs = scipy_median_us(path, "--pairs");
  std::filesystem::remove(path);
  std::printf("LM warm-start fix, median over %d fixes: wcefuse %.2f us\n", kProblemSet * 10, ours);
  if (compact > 0) std::printf("  scipy least_squares(lm), same compact residuals: %.1f us -> ratio %.0fx (goal >= 50x)\n", compact, compact / ours);
  if (pairs > 0) std::printf("  scipy least_squares(lm), explicit 36-pair residuals: %.1f us -> ratio %.0fx\n", pairs, pairs / ours);
  if (compact <= 0) std::printf("  scipy baseline unavailable (needs /usr/bin/python3 with python3-scipy)\n");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  if (std::getenv("WF_BENCH_NO_BASELINE") == nullptr) report_baseline_ratio();
  benchmark::Shutdown();
  return 0;
}
