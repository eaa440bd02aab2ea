// The sign-off as a sweep measure (docs/sweep.md, "Sign-off"), its manifest and merge side only: one
// sign-off job per formats set with a content-only id, the result file read back (a fake one here: the
// real flow takes minutes, scripts/sweep_signoff_point.sh runs it), and its figures joined to the set's
// rows of the table, byte for byte the same on every merge; the committed study manifest is legal.
#include "host/sweep/manifest.hpp"
#include "host/sweep/point.hpp"
#include "host/sweep/runner.hpp"
#include "host/sweep/signoff.hpp"
#include "tests/sweep/manifest_error.hpp"

#include "golden/common/io/atomic_file.hpp"
#include "golden/testbed/scenario_error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace wf::host {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wf_sweep_signoff_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d / "points");
  fs::create_directories(d / "signoff");
  return d;
}

std::string manifest(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "m.toml";
  std::ofstream(p) << text;
  return p.string();
}

using sweep_test::error_of;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

const std::string kTwoSets =
    "[sweep]\nformats = [\"chip\", \"pos44\"]\nscenarios = [\"speed_70mm_s\"]\nmethods = [\"odometry-imu\"]\n"
    "measure = [\"added_error\", \"signoff\"]\n[formats.pos44.Pos]\nw = 44\n";

/// A flow's signoff.json as scripts/syn/signoff_report.py writes it (the fields the sweep reads).
const std::string kFakeReport = R"({"netlist": "wf_top.v", "ge": 72461.9, "cells": 40000, "flops": 2500,
  "fmax_mhz": 21.512, "clock_mhz": 0.00535, "energy_nj_per_sample": 281.8123, "power_scenario": "tracks_3d_1",
  "gate_level_mismatches": 0, "gate_level_records": 3000, "formats_pkg_sha256": "ab12", "flow_seconds": 431})";

TEST(SweepSignoff, OneJobPerFormatsSetWithContentIds) {
  const fs::path d = temp_dir("ids");
  const SweepManifest m = read_manifest(manifest(d, kTwoSets));
  const std::vector<SignoffPoint> s = signoff_points(m);
  ASSERT_EQ(s.size(), 2u);  // one per set, not per point
  EXPECT_EQ(s[0].formats, "chip");
  EXPECT_EQ(s[1].formats, "pos44");
  EXPECT_EQ(s[0].id, "signoff-chip-" + s[0].hash);
  EXPECT_NE(s[0].hash, s[1].hash);
  EXPECT_EQ(signoff_points(read_manifest(manifest(d, kTwoSets)))[1].id, s[1].id);  // same manifest, same ids
  // Other activity scenarios are another sign-off.
  const SweepManifest m2 = read_manifest(manifest(d,
      "[sweep]\nformats = [\"chip\", \"pos44\"]\nscenarios = [\"speed_70mm_s\"]\nmethods = [\"odometry-imu\"]\n"
      "measure = [\"added_error\", \"signoff\"]\nsignoff_activity = [\"tracks_3d_1\"]\n[formats.pos44.Pos]\nw = 44\n"));
  EXPECT_EQ(m2.signoff_activity, std::vector<std::string>{"tracks_3d_1"});
  EXPECT_NE(signoff_points(m2)[0].hash, s[0].hash);
  // Without the measure, no sign-off job.
  EXPECT_TRUE(signoff_points(read_manifest(manifest(d, "[sweep]\nscenarios = [\"speed_70mm_s\"]\n"))).empty());
  fs::remove_all(d);
}

TEST(SweepSignoff, ManifestKeysReadStrictly) {
  const fs::path d = temp_dir("strict");
  const std::string head = "[sweep]\nscenarios = [\"speed_70mm_s\"]\n";
  EXPECT_NE(error_of(manifest(d, head + "measure = [\"signoff\"]\n")).find("must list \"added_error\""), std::string::npos);
  EXPECT_NE(error_of(manifest(d, head + "measure = [\"added_error\", \"signoff\", \"signoff\"]\n")).find("listed twice"),
            std::string::npos);
  const std::string e = error_of(manifest(d, head + "measure = [\"added_error\", \"signoff\"]\nsignoff_activity = [\"nope\"]\n"));
  EXPECT_NE(e.find(":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("signoff_activity"), std::string::npos) << e;
  EXPECT_NE(error_of(manifest(d, head + "signoff_activity = [\"tracks_3d_1\"]\n")).find("does not list \"signoff\""),
            std::string::npos);
  fs::remove_all(d);
}

TEST(SweepSignoff, ResultFileRoundTripAndJoinIsByteStable) {
  const fs::path d = temp_dir("join");
  const SweepManifest m = read_manifest(manifest(d, kTwoSets));
  const std::vector<SweepPoint> points = sweep_points(m);
  const std::vector<SignoffPoint> sos = signoff_points(m);
  ASSERT_EQ(points.size(), 2u);
  for (const SweepPoint& p : points) {  // fake point results
    PointResult r;
    r.point = p;
    r.samples = 500;
    r.applies = true;
    r.precision.method = p.method;
    r.precision.rows = 500;
    r.precision.pos_mean_mm = p.formats == "chip" ? 0.001 : 0.01;
    r.precision.pos_max_mm = 0.02;
    golden::io::write_file_atomic(point_file(d, p), point_json(r));
  }
  // Only the chip's sign-off has run: the merge names the missing one.
  const SignoffResult chip = signoff_from_report(sos[0], kFakeReport, "fake");
  EXPECT_DOUBLE_EQ(chip.ge, 72461.9);
  ASSERT_TRUE(chip.nj_per_sample.has_value());
  EXPECT_DOUBLE_EQ(*chip.nj_per_sample, 281.8123);
  golden::io::write_file_atomic(signoff_file(d, sos[0]), signoff_json(chip));
  EXPECT_EQ(pending_signoffs(sos, d).size(), 1u);
  try {
    merge_points(points, d, sos);
    ADD_FAILURE() << "merged without pos44's sign-off";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(sos[1].id), std::string::npos) << e.what();
  }
  // pos44's flow stopped on mismatches: a result with area and timing, no energy.
  SignoffResult bad = signoff_from_report(sos[1], R"({"ge": 70000.0, "flops": 2400, "fmax_mhz": 22.0})", "fake");
  bad.mismatches = 7;
  golden::io::write_file_atomic(signoff_file(d, sos[1]), signoff_json(bad));
  const std::optional<SignoffResult> back = read_signoff(signoff_file(d, sos[1]), sos[1]);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->mismatches, 7);
  EXPECT_FALSE(back->nj_per_sample.has_value());
  EXPECT_FALSE(read_signoff(signoff_file(d, sos[1]), sos[0]).has_value());  // another job's file
  EXPECT_TRUE(pending_signoffs(sos, d).empty());

  merge_points(points, d, sos);
  const std::string csv = slurp(d / "sweep.csv");
  const std::string json = slurp(d / "sweep.json");
  EXPECT_NE(csv.find(",signoff_ge,signoff_fmax_mhz,signoff_nj_per_sample,signoff_mismatches\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",met,72461.9,21.512,281.8123,0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",70000.0,22.000,-,7\n"), std::string::npos) << csv;
  EXPECT_NE(json.find("\"signoff_nj_per_sample\": null"), std::string::npos) << json;
  merge_points(points, d, sos);
  EXPECT_EQ(slurp(d / "sweep.csv"), csv);
  EXPECT_EQ(slurp(d / "sweep.json"), json);

  // A table without the measure says so in every row.
  EXPECT_NE(sweep_csv({*read_point(point_file(d, points[0]), points[0])}).find(",-,-,-,-\n"), std::string::npos);
  fs::remove_all(d);
}

// The committed study (docs/sweep.md, "The study"): every set legal, at least 20 besides the chip's, every
// scenario of golden/scenarios, both measures.
TEST(SweepStudy, PrecisionManifestIsLegalAndComplete) {
  const SweepManifest m = read_manifest("study/precision.toml");
  EXPECT_GE(m.formats_sets.size(), 21u);
  EXPECT_EQ(m.formats_sets.front().name, "chip");
  std::size_t scenarios = 0;
  for (const auto& e : fs::directory_iterator("golden/scenarios")) scenarios += e.path().extension() == ".toml" ? 1 : 0;
  EXPECT_EQ(m.scenario_files.size(), scenarios);
  EXPECT_EQ(m.methods.size(), 3u);
  EXPECT_TRUE(measures(m, kMeasureAddedError));
  EXPECT_EQ(signoff_points(m).size(), m.formats_sets.size());
}

// study/exam_8h_seeds.toml takes some of the study's sets by name (sets_from): each is the study's set
// (the same hash), so its results are of the same set under the same name.
TEST(SweepStudy, TheSeedStudysSetsAreTheStudys) {
  const SweepManifest study = read_manifest("study/precision.toml");
  const SweepManifest seeds = read_manifest("study/exam_8h_seeds.toml");
  EXPECT_EQ(seeds.sets_file, fs::weakly_canonical("study/precision.toml").string());
  EXPECT_EQ(seeds.base_file, study.base_file);
  ASSERT_GE(seeds.formats_sets.size(), 2u);
  for (const FormatsSet& s : seeds.formats_sets) {
    const auto same = std::find_if(study.formats_sets.begin(), study.formats_sets.end(),
                                   [&](const FormatsSet& t) { return t.name == s.name; });
    ASSERT_NE(same, study.formats_sets.end()) << s.name << " is not a set of study/precision.toml";
    EXPECT_EQ(same->sha256, s.sha256) << s.name << " differs from study/precision.toml's";
  }
  EXPECT_GT(seeds.seeds.size(), 1u);
}


// A committed study's results are its manifest's points, all of them: every point file and sign-off file is
// named by an id (a hash) the manifest gives today, and every point and sign-off has its file. A change of the chip's formats that a study's base does not undo
// would change its sets, so their ids, and the results would be of other sets than the manifest's.
void expect_results_are_the_manifests(const std::string& manifest_file, const fs::path& results) {
  SCOPED_TRACE(manifest_file);
  const SweepManifest m = read_manifest(manifest_file);
  std::vector<std::string> ids;
  for (const SweepPoint& p : sweep_points(m)) ids.push_back(p.id + ".json");
  std::size_t points = 0;
  for (const auto& e : fs::directory_iterator(results / "points")) {
    ++points;
    EXPECT_NE(std::find(ids.begin(), ids.end(), e.path().filename().string()), ids.end())
        << e.path().string() << " is not a point of " << manifest_file;
  }
  EXPECT_EQ(points, ids.size()) << manifest_file << ": the committed study is whole, every point has its result";
  std::vector<std::string> hashes;
  for (const SignoffPoint& s : signoff_points(m)) hashes.push_back(s.hash + ".json");
  std::size_t signoffs = 0;
  if (fs::exists(results / "signoff")) {
    for (const auto& e : fs::directory_iterator(results / "signoff")) {
      if (e.path().extension() != ".json") continue;
      ++signoffs;
      EXPECT_NE(std::find(hashes.begin(), hashes.end(), e.path().filename().string()), hashes.end())
          << e.path().string() << " is not a sign-off of " << manifest_file;
    }
  }
  EXPECT_EQ(signoffs, hashes.size()) << manifest_file << ": every set's sign-off is committed";
}

TEST(SweepStudy, TheCommittedResultsAreTheManifestsPoints) {
  expect_results_are_the_manifests("study/precision.toml", "study/results/precision");
  expect_results_are_the_manifests("study/exam_8h_seeds.toml", "study/results/exam_8h_seeds");
}

}  // namespace
}  // namespace wf::host
