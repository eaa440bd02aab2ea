// The bench's rows over seeds and results.json (golden/experiments/bench) on the hand-made run of
// tests/eval/data/handmade, whose errors are known by construction (its README.md): every expected number
// is worked out by hand.
#include "golden/experiments/bench/testbed_fit.hpp"
#include "golden/experiments/bench/thesis_bench.hpp"

#include "golden/common/io/track_csv.hpp"
#include "golden/common/io/truth_csv.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

namespace wf::golden::fusion {
namespace {

const std::string kDir = "tests/eval/data/handmade/";

struct HandMade {
  std::vector<TruthSample> truth = io::read_truth_csv(kDir + "truth.csv");
  std::vector<TrackSample> magnetic = io::read_track_csv(kDir + "track_magnetic_float.csv");
  std::vector<TrackSample> odometry = io::read_track_csv(kDir + "track_odometry-imu_float.csv");
};

TEST(BenchResults, SeedSummaryIsStudentT) {
  const eval::SeedSummary s = eval::summarize_seeds({1.0, 2.0, 3.0});
  EXPECT_EQ(s.n, 3u);
  EXPECT_NEAR(s.mean, 2.0, 1e-12);
  EXPECT_NEAR(s.ci95, 4.303 * 1.0 / std::sqrt(3.0), 1e-12);  // sample sd 1, t(0.975, 2) = 4.303
  const eval::SeedSummary one = eval::summarize_seeds({5.0, eval::kNaN});
  EXPECT_EQ(one.n, 1u);
  EXPECT_NEAR(one.mean, 5.0, 1e-12);
  EXPECT_TRUE(std::isnan(one.ci95));
  EXPECT_TRUE(std::isnan(eval::summarize_seeds({}).mean));
  EXPECT_NEAR(eval::student_t95(9), 2.262, 1e-12);
  EXPECT_NEAR(eval::student_t95(1000), 1.962, 1e-3);
}

TEST(BenchResults, TableArithmeticOnTheHandMadeRun) {
  const HandMade h;
  // Odometry: final error 1 mm over a 4 mm push.
  EXPECT_NEAR(distance_error_pct(h.truth, h.odometry), 25.0, 1e-9);
  const std::map<std::string, std::vector<TrackSample>> tracks = {{"magnetic", h.magnetic}, {"odometry", h.odometry}};
  const MethodErrors e = method_errors(h.truth, tracks);
  std::map<std::string, std::vector<TrackSample>> shorter = tracks;
  shorter.at("odometry").resize(4);  // errors 0, 0.5, 1, 0.5: mean 0.5 over 4 samples
  const std::vector<MethodErrors> runs = {e, method_errors(h.truth, shorter)};
  EXPECT_NEAR(pooled_mean(runs, "odometry"), (0.6 * 5 + 0.5 * 4) / 9, 1e-12);
  EXPECT_NEAR(mean_of_means(runs, "odometry"), 0.55, 1e-12);
  EXPECT_NEAR(reduction_pct(0.6, 0.8), 25.0, 1e-9);
  EXPECT_TRUE(std::isnan(pooled_mean(runs, "missing")));
}

// A bench of two "seeds" of the hand-made run, built the way run_thesis_bench builds its rows.
BenchResult hand_made_bench() {
  const HandMade h;
  const MethodErrors e = method_errors(h.truth, {{"magnetic", h.magnetic}});
  BenchResult r;
  r.seeds = 2;
  ResultRow mean = thesis_reference("stationary_60s", "magnetic", "error_mean_mm");
  mean.values = {e.at("magnetic").mean_mm, e.at("magnetic").mean_mm + 0.2};  // 0.8, 1.0
  ResultRow line = thesis_reference("m1_line_300mm", "odometry-imu", "distance_error_pct");
  line.values = {distance_error_pct(h.truth, h.odometry), 25.0};
  ResultRow none = thesis_reference("alpha_fixed_0.2", "magnetofuse", "error_mean_mm");
  none.values = {0.6};
  for (ResultRow* row : {&mean, &line, &none}) {
    row->summary = eval::summarize_seeds(row->values);
    r.rows.push_back(*row);
  }
  return r;
}

TEST(BenchResults, ThesisReferenceAndRoles) {
  const ResultRow fit = thesis_reference("stationary_60s", "magnetic", "error_sd_mm");
  EXPECT_EQ(fit.role, Role::kFit);
  EXPECT_NEAR(fit.thesis, 0.86, 1e-12);
  EXPECT_EQ(fit.source, "Fig 6.4");
  EXPECT_EQ(thesis_reference("speed_70mm_s", "magnetic", "error_mean_mm").role, Role::kFit);
  EXPECT_EQ(thesis_reference("speed_30mm_s", "magnetic", "error_mean_mm").role, Role::kPrediction);
  EXPECT_EQ(thesis_reference("m1_peristalsis_150mm", "odometry-imu", "distance_error_pct").role, Role::kPrediction);
  EXPECT_TRUE(std::isnan(thesis_reference("gut_motion_shift", "magnetic", "error_mean_mm").thesis));
  EXPECT_EQ(role_name(Role::kFit), "fit");
  EXPECT_EQ(role_name(Role::kPrediction), "prediction");
}

TEST(BenchResults, JsonSchema) {
  const nlohmann::json j = nlohmann::json::parse(results_json(hand_made_bench()));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 3u);
  const std::set<std::string> keys = {"experiment", "method", "metric", "mean", "ci95", "thesis", "role"};
  for (const auto& row : j) {
    std::set<std::string> have;
    for (const auto& [k, v] : row.items()) have.insert(k);
    EXPECT_EQ(have, keys);
    EXPECT_TRUE(row["experiment"].is_string());
    EXPECT_TRUE(row["method"].is_string());
    EXPECT_TRUE(row["mean"].is_number());
    EXPECT_TRUE(row["ci95"].is_number() || row["ci95"].is_null());
    EXPECT_TRUE(row["thesis"].is_number() || row["thesis"].is_null());
    EXPECT_TRUE(row["role"] == "fit" || row["role"] == "prediction");
  }
  EXPECT_EQ(j[0]["experiment"], "stationary_60s");
  EXPECT_EQ(j[0]["role"], "fit");
  EXPECT_NEAR(j[0]["mean"].get<double>(), 0.9, 1e-12);
  EXPECT_NEAR(j[0]["ci95"].get<double>(), 12.706 * std::sqrt(0.02) / std::sqrt(2.0), 1e-9);  // sd of {0.8, 1.0}
  EXPECT_NEAR(j[0]["thesis"].get<double>(), 1.82, 1e-12);
  EXPECT_EQ(j[1]["metric"], "distance_error_pct");
  EXPECT_NEAR(j[1]["mean"].get<double>(), 25.0, 1e-9);
  EXPECT_NEAR(j[1]["ci95"].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(j[1]["role"], "prediction");
  EXPECT_TRUE(j[2]["thesis"].is_null());
  EXPECT_TRUE(j[2]["ci95"].is_null());  // one seed: no interval
}

TEST(BenchResults, MarkdownSplitsFitAndPredictions) {
  const std::string md = results_markdown(hand_made_bench(), "# t\n");
  const auto fit = md.find("## Fit set");
  const auto pred = md.find("## Predictions");
  ASSERT_NE(fit, std::string::npos);
  ASSERT_NE(pred, std::string::npos);
  const auto row = md.find("| stationary_60s | magnetic | error_mean_mm | 1.82 | 0.90 ± 1.27 | Fig 6.4 |");
  EXPECT_NE(row, std::string::npos) << md;
  EXPECT_LT(fit, row);
  EXPECT_LT(row, pred);
  EXPECT_NE(md.find("| alpha_fixed_0.2 | magnetofuse | error_mean_mm | – | 0.60 | – |"), std::string::npos) << md;
}

TEST(BenchResults, FitLossAndTolerance) {
  const BenchResult r = hand_made_bench();
  // Only the fit row counts: (0.9 - 1.82) / 0.86 (the thesis's own sd is larger than 15 %).
  EXPECT_NEAR(fit_tolerance(r.rows[0]), 0.86, 1e-12);
  EXPECT_NEAR(fit_tolerance(r.rows[1]), 0.15 * 3.1, 1e-12);
  EXPECT_NEAR(fit_loss(r.rows), std::pow((0.9 - 1.82) / 0.86, 2), 1e-12);
}

// The hand-made bench as two seed jobs' parts: seed 0 has every row, seed 1 all but the one-seed row.
std::vector<BenchResult> hand_made_parts() {
  const BenchResult whole = hand_made_bench();
  std::vector<BenchResult> parts(2);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    for (const ResultRow& row : whole.rows) {
      if (k >= row.values.size()) continue;
      ResultRow one;
      one.experiment = row.experiment;
      one.method = row.method;
      one.metric = row.metric;
      one.values = {row.values[k]};
      parts[k].rows.push_back(one);
    }
  }
  return parts;
}

// A seed file keeps the very doubles (non-finite ones too) and is refused when it is another seed's, from
// other inputs, or cut short; the merge of the parts in seed order is the whole bench, byte for byte.
TEST(BenchResults, SeedFilesRoundTripAndMergeToTheWhole) {
  std::vector<BenchResult> parts = hand_made_parts();
  parts[1].rows[1].values = {0.1 + 0.2};  // a double with no short decimal form
  BenchResult odd = parts[0];
  odd.rows[0].values = {eval::kNaN};
  odd.rows[1].values = {std::numeric_limits<double>::infinity()};
  odd.rows[2].values = {-std::numeric_limits<double>::infinity()};
  for (const BenchResult& p : {parts[0], parts[1], odd}) {
    const std::string text = seed_rows_json(p, 3, "abc");
    const std::optional<BenchResult> back = read_seed_rows(text, 3, "abc");
    ASSERT_TRUE(back.has_value()) << text;
    ASSERT_EQ(back->rows.size(), p.rows.size());
    for (std::size_t i = 0; i < p.rows.size(); ++i) {
      EXPECT_EQ(back->rows[i].experiment, p.rows[i].experiment);
      EXPECT_EQ(back->rows[i].metric, p.rows[i].metric);
      ASSERT_EQ(back->rows[i].values.size(), 1u);
      const double a = back->rows[i].values[0];
      const double b = p.rows[i].values[0];
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << a << " vs " << b;
    }
    EXPECT_FALSE(read_seed_rows(text, 2, "abc").has_value());   // another seed's file
    EXPECT_FALSE(read_seed_rows(text, 3, "abd").has_value());   // other inputs
    EXPECT_FALSE(read_seed_rows(text.substr(0, text.size() / 2), 3, "abc").has_value());  // half-written
  }
  EXPECT_FALSE(read_seed_rows("", 0, "abc").has_value());
  BenchOptions o;
  o.out_dir = "";  // no summary CSVs
  const BenchResult merged = merge_bench_seeds(o, hand_made_parts());
  EXPECT_EQ(merged.seeds, 2);
  EXPECT_EQ(results_json(merged), results_json(hand_made_bench()));
}

// The inputs hash follows what decides a seed's rows, and names a damaged scenario before any job runs.
TEST(BenchResults, InputsHashCoversScenarioBytesOverlayArithAndProgram) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wf_bench_inputs_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator("golden/scenarios"))
    if (e.path().extension() == ".toml") fs::copy_file(e.path(), dir / e.path().filename());
  BenchOptions o;
  o.scenarios_dir = dir.string();
  const std::string base = bench_inputs_sha256(o, "p");
  EXPECT_EQ(bench_inputs_sha256(o, "p"), base);
  EXPECT_NE(bench_inputs_sha256(o, "q"), base);
  BenchOptions fixed = o;
  fixed.arith = "fixed";
  EXPECT_NE(bench_inputs_sha256(fixed, "p"), base);
  BenchOptions overlay = o;
  overlay.overlay_text = "# nothing\n";
  EXPECT_NE(bench_inputs_sha256(overlay, "p"), base);
  std::ofstream(dir / "line_300mm.toml", std::ios::app) << "# a comment changes the bytes\n";
  EXPECT_NE(bench_inputs_sha256(o, "p"), base);
  fs::remove(dir / "belt_motion_2.toml");
  try {
    (void)bench_inputs_sha256(o, "p");
    ADD_FAILURE() << "a missing scenario was not named";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("belt_motion_2.toml"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wf::golden::fusion
