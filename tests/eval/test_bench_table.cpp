// The bench's table arithmetic on the hand-made run of tests/eval/data/handmade, whose errors are
// known by construction (its README.md): every number below is worked out by hand from the CSV files.
#include "golden/experiments/bench/thesis_bench.hpp"

#include "golden/common/io/track_csv.hpp"
#include "golden/common/io/truth_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace wf::golden::fusion {
namespace {

const std::string kDir = "tests/eval/data/handmade/";

struct HandMade {
  std::vector<TruthSample> truth = io::read_truth_csv(kDir + "truth.csv");
  std::map<std::string, std::vector<TrackSample>> tracks = {
      {"magnetic", io::read_track_csv(kDir + "track_magnetic_float.csv")},
      {"odometry", io::read_track_csv(kDir + "track_odometry-imu_float.csv")},
  };
};

BenchRow empty_row() { return {"experiment", "metric", "thesis", {}}; }

TEST(BenchTable, ErrorsComeFromEval) {
  const HandMade h;
  const MethodErrors e = method_errors(h.truth, h.tracks);
  // magnetic follows the body: lumen errors 0, 0, 2, 2, 0 mm; odometry: 0, 0.5, 1, 0.5, 1 mm.
  EXPECT_EQ(e.at("magnetic").n, 5u);
  EXPECT_NEAR(e.at("magnetic").mean_mm, 0.8, 1e-12);
  EXPECT_NEAR(e.at("magnetic").std_mm, std::sqrt(0.96), 1e-12);
  EXPECT_NEAR(e.at("odometry").mean_mm, 0.6, 1e-12);
  EXPECT_NEAR(e.at("odometry").std_mm, std::sqrt(0.14), 1e-12);
}

TEST(BenchTable, MeanSdAndMeanRows) {
  const HandMade h;
  const MethodErrors e = method_errors(h.truth, h.tracks);
  const BenchRow sd = mean_sd_row(empty_row(), e);
  EXPECT_EQ(sd.value.at("magnetic"), "0.80 ± 0.98");
  EXPECT_EQ(sd.value.at("odometry"), "0.60 ± 0.37");
  EXPECT_EQ(sd.experiment, "experiment");
  const BenchRow mean = mean_row(empty_row(), e);
  EXPECT_EQ(mean.value.at("magnetic"), "0.80");
  EXPECT_EQ(mean.value.at("odometry"), "0.60");
}

TEST(BenchTable, PooledMeanWeightsRunsBySamples) {
  const HandMade h;
  HandMade shorter;
  shorter.tracks.at("odometry").resize(4);  // errors 0, 0.5, 1, 0.5: mean 0.5 over 4 samples
  const std::vector<MethodErrors> runs = {method_errors(h.truth, h.tracks),
                                          method_errors(shorter.truth, shorter.tracks)};
  // (0.6 * 5 + 0.5 * 4) / 9 = 0.5556; the unweighted mean of the two means would be 0.55.
  EXPECT_EQ(pooled_mean_row(empty_row(), runs).value.at("odometry"), "0.56");
  EXPECT_EQ(pooled_mean_row(empty_row(), runs).value.at("magnetic"), "0.80");
}

TEST(BenchTable, ReductionAgainstTheReference) {
  const HandMade h;
  const std::vector<MethodErrors> runs = {method_errors(h.truth, h.tracks), method_errors(h.truth, h.tracks)};
  const BenchRow row = reduction_row(empty_row(), runs, "magnetic");
  EXPECT_EQ(row.value.at("magnetic"), "0.80 (0.00 %)");
  EXPECT_EQ(row.value.at("odometry"), "0.60 (25.00 %)");  // 1 - 0.6 / 0.8
}

TEST(BenchTable, ZShiftPeakAndNet) {
  const HandMade h;
  const auto& mag = h.tracks.at("magnetic");  // z: 60, 60, 62, 62, 60 mm
  const ZShift lifted = z_shift(mag, 0.01, 0.07);
  EXPECT_NEAR(lifted.peak_mm, 2.0, 1e-9);
  EXPECT_NEAR(lifted.net_mm, 2.0, 1e-9);
  const ZShift back = z_shift(mag, 0.01, 0.09);
  EXPECT_NEAR(back.peak_mm, 2.0, 1e-9);
  EXPECT_NEAR(back.net_mm, 0.0, 1e-9);
  EXPECT_TRUE(std::isnan(z_shift(mag, -1.0, 0.09).net_mm));  // no sample before the interval
}

TEST(BenchTable, Numbers) {
  EXPECT_EQ(table_number(1.005e3), "1005.00");
  EXPECT_EQ(table_number(eval::kNaN), "n/a");
}

}  // namespace
}  // namespace wf::golden::fusion
