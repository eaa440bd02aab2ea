// Sweep manifests (docs/sweep.md): read strictly with FILE:LINE and the key; the cross product of the
// axes; point ids derived from the content only.
#include "host/sweep/manifest.hpp"
#include "tests/sweep/manifest_error.hpp"

#include "golden/testbed/scenario_error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace wf::host {
namespace {

namespace fs = std::filesystem;

/// Writes `text` to a manifest file under the temporary directory and returns its path.
std::string manifest(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("wf_sweep_" + std::to_string(::getpid()) + "_" + name + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

using sweep_test::error_of;

const std::string kAxes = "[sweep]\nscenarios = [\"speed_70mm_s\", \"line_150mm\"]\nmethods = [\"odometry-imu\", \"magnetofuse\"]\n";

TEST(SweepManifest, CrossProductOfTheAxes) {
  const std::string f = manifest("axes", kAxes + "seeds = [3, 4]\n"
                                                 "formats = [\"chip\", \"pos37\"]\n"
                                                 "[formats.pos37.Pos]\nw = 37\n");
  const SweepManifest m = read_manifest(f);
  ASSERT_EQ(m.formats_sets.size(), 2u);
  EXPECT_NE(m.formats_sets[0].sha256, m.formats_sets[1].sha256);
  EXPECT_TRUE(is_compiled_set(m.formats_sets[0]));
  EXPECT_FALSE(is_compiled_set(m.formats_sets[1]));
  const std::vector<SweepPoint> points = sweep_points(m);
  ASSERT_EQ(points.size(), 2u * 2u * 2u * 2u);
  std::set<std::string> ids;
  for (const SweepPoint& p : points) ids.insert(p.id);
  EXPECT_EQ(ids.size(), points.size());
  EXPECT_EQ(points.front().id.rfind("chip-speed_70mm_s-odometry-imu-s3-", 0), 0u) << points.front().id;
}

TEST(SweepManifest, IdsDependOnContentNotOnTheFile) {
  // Same axes in another file, another order of keys: the same ids.
  const std::string a = manifest("id_a", kAxes);
  const std::string b = manifest("id_b", "[sweep]\nmethods = [\"odometry-imu\", \"magnetofuse\"]\n"
                                         "scenarios = [\"speed_70mm_s\", \"line_150mm\"]\n");
  const auto pa = sweep_points(read_manifest(a));
  const auto pb = sweep_points(read_manifest(b));
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t k = 0; k < pa.size(); ++k) EXPECT_EQ(pa[k].id, pb[k].id);
  // A changed setting that decides the result changes every id.
  const auto pc = sweep_points(read_manifest(manifest("id_c", kAxes + "max_samples = 100\n")));
  for (std::size_t k = 0; k < pa.size(); ++k) EXPECT_NE(pa[k].id, pc[k].id);
  // Without seeds, each scenario's own seed.
  EXPECT_EQ(pa.front().seed, 1u);
}

TEST(SweepManifest, RefusesBadManifestsAtTheirLine) {
  const auto expect = [](const std::string& name, const std::string& text, const std::string& what) {
    const std::string f = manifest(name, text);
    const std::string e = error_of(f);
    EXPECT_NE(e.find(f + ":"), std::string::npos) << name << ": " << e;
    EXPECT_NE(e.find(what), std::string::npos) << name << ": " << e;
  };
  expect("unknown_key", kAxes + "sedes = [1]\n", "sweep.sedes");
  expect("unknown_table", kAxes + "[sweeps]\n", "sweeps");
  expect("bad_method", "[sweep]\nscenarios = [\"line_150mm\"]\nmethods = [\"kalman\"]\n", ":3: key 'sweep.methods'");
  expect("no_scenario", "[sweep]\nscenarios = [\"no_such\"]\n", ":2: key 'sweep.scenarios'");
  expect("no_scenarios", "[sweep]\nmethods = [\"magnetofuse\"]\n", "sweep.scenarios");
  expect("bad_seed", kAxes + "seeds = [1.5]\n", "sweep.seeds");
  expect("bad_measure", kAxes + "measure = [\"area\"]\n", "sweep.measure");
  expect("unknown_set", kAxes + "formats = [\"wide\"]\n", "'wide' is neither");
  expect("unused_set", kAxes + "[formats.wide.Pos]\nw = 50\n", "formats.wide");
  expect("bad_override", kAxes + "formats = [\"w\"]\n[formats.w.Pos]\nw = 99\n", "formats.w.Pos.w");
  expect("broken_rule", kAxes + "formats = [\"w\"]\n[formats.w.Quat]\nw = 20\n", "rule");
  expect("no_sweep", "[formats]\n", "[sweep]");
}

TEST(SweepManifest, AKnobIsPartOfTheSetAndItsHash) {
  const SweepManifest m = read_manifest(manifest("knob", kAxes + "formats = [\"chip\", \"newton3\"]\n"
                                                                 "[formats.newton3]\nisqrt_newton_steps = 3\n"));
  ASSERT_EQ(m.formats_sets.size(), 2u);
  EXPECT_NE(m.formats_sets[0].sha256, m.formats_sets[1].sha256);  // the same formats, another knob
  EXPECT_FALSE(is_compiled_set(m.formats_sets[1]));
  ASSERT_EQ(m.formats_sets[1].knobs.at(0).name, std::string("IsqrtNewtonSteps"));
  EXPECT_EQ(m.formats_sets[1].knobs.at(0).value, 3);
  const std::string bad = manifest("bad_knob", kAxes + "formats = [\"n\"]\n[formats.n]\nisqrt_newton_steps = 9\n");
  const std::string e = error_of(bad);
  EXPECT_NE(e.find(bad + ":6"), std::string::npos) << e;
  EXPECT_NE(e.find("isqrt_newton_steps"), std::string::npos) << e;
}

TEST(SweepManifest, SetsNarrowTheAxisWithoutChangingIds) {
  const std::string f = manifest("sets", kAxes + "formats = [\"chip\", \"pos37\", \"newton3\"]\n"
                                                 "[formats.pos37.Pos]\nw = 37\n"
                                                 "[formats.newton3]\nisqrt_newton_steps = 3\n");
  const SweepManifest whole = read_manifest(f);
  const SweepManifest two = with_sets(whole, {"newton3", "chip"});
  ASSERT_EQ(two.formats_sets.size(), 2u);
  EXPECT_EQ(two.formats_sets[0].name, "newton3");  // the order given, not the manifest's
  EXPECT_EQ(two.formats_sets[1].name, "chip");
  // A set's points and sign-off keep their ids: what a narrowed sweep leaves is the whole manifest's.
  std::set<std::string> ids;
  for (const SweepPoint& p : sweep_points(whole)) ids.insert(p.id);
  for (const SweepPoint& p : sweep_points(two)) EXPECT_EQ(ids.count(p.id), 1u) << p.id;
  EXPECT_EQ(sweep_points(two).size(), sweep_points(whole).size() * 2 / 3);
  const auto error = [&](const std::vector<std::string>& names) {
    try {
      (void)with_sets(whole, names);
    } catch (const golden::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({"pos4"}).find("'pos4' is not on the manifest's formats axis (chip, pos37, newton3)"), std::string::npos)
      << error({"pos4"});
  EXPECT_NE(error({"chip", "chip"}).find("lists 'chip' twice"), std::string::npos) << error({"chip", "chip"});
  EXPECT_NE(error({}).find(f), std::string::npos) << error({});
}

TEST(SweepManifest, AFormatsSetMayBeAFile) {
  const fs::path dir = fs::temp_directory_path();
  const fs::path set = dir / ("wf_sweep_" + std::to_string(::getpid()) + "_pos37.toml");
  std::ofstream(set) << "[formats.Pos]\nw = 37\n";
  const std::string inline_set = manifest("inline", kAxes + "formats = [\"p\"]\n[formats.p.Pos]\nw = 37\n");
  const std::string file_set = manifest("file", kAxes + "formats = [\"p\"]\n[formats]\np = \"" + set.filename().string() + "\"\n");
  EXPECT_EQ(read_manifest(inline_set).formats_sets[0].sha256, read_manifest(file_set).formats_sets[0].sha256);
}

// [sweep] base: the formats every set starts from ("chip" names the base alone), so a study keeps its sets
// when the compiled chip's formats change; a set's override of what the base sets wins.
TEST(SweepManifest, ABaseIsWhereEverySetStarts) {
  const fs::path base = fs::temp_directory_path() / ("wf_sweep_" + std::to_string(::getpid()) + "_base.toml");
  std::ofstream(base) << "[formats]\nisqrt_newton_steps = 3\n[formats.Pos]\nw = 37\n";
  const SweepManifest based = read_manifest(manifest("based", kAxes + "base = \"" + base.filename().string() +
                                                                  "\"\nformats = [\"chip\", \"n1\"]\n"
                                                                  "[formats.n1]\nisqrt_newton_steps = 1\n"));
  const SweepManifest spelled = read_manifest(
      manifest("spelled", kAxes + "formats = [\"b\", \"n1\"]\n"
                                  "[formats.b]\nisqrt_newton_steps = 3\n[formats.b.Pos]\nw = 37\n"
                                  "[formats.n1]\nisqrt_newton_steps = 1\n[formats.n1.Pos]\nw = 37\n"));
  ASSERT_EQ(based.formats_sets.size(), 2u);
  EXPECT_EQ(based.formats_sets[0].sha256, spelled.formats_sets[0].sha256);  // "chip" is the base
  EXPECT_EQ(based.formats_sets[1].sha256, spelled.formats_sets[1].sha256);
  EXPECT_FALSE(is_compiled_set(based.formats_sets[0]));
  EXPECT_EQ(based.formats_sets[1].knobs.at(0).value, 1);
  EXPECT_EQ(based.base_file, fs::weakly_canonical(base).string());
  const std::string missing = manifest("no_base", kAxes + "base = \"nowhere.toml\"\n");
  const std::string e = error_of(missing);
  EXPECT_NE(e.find("base"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere.toml"), std::string::npos) << e;
}

// [sweep] sets_from: the sets of another manifest by name (with its base), none defined here; one level.
TEST(SweepManifest, SetsFromAnotherManifestAreItsSets) {
  const std::string study = manifest("study", kAxes + "formats = [\"chip\", \"pos37\", \"newton3\"]\n"
                                                      "[formats.pos37.Pos]\nw = 37\n[formats.newton3]\nisqrt_newton_steps = 3\n");
  const std::string study_name = fs::path(study).filename().string();
  const std::string axes = "[sweep]\nscenarios = [\"line_150mm\"]\nsets_from = \"" + study_name + "\"\n";
  const SweepManifest seeds = read_manifest(manifest("seeds", axes + "formats = [\"newton3\", \"chip\"]\n"));
  const SweepManifest whole = read_manifest(study);
  ASSERT_EQ(seeds.formats_sets.size(), 2u);
  EXPECT_EQ(seeds.formats_sets[0].sha256, whole.formats_sets[2].sha256);
  EXPECT_EQ(seeds.formats_sets[1].sha256, whole.formats_sets[0].sha256);
  EXPECT_EQ(seeds.sets_file, fs::weakly_canonical(study).string());
  const auto refused = [&](const std::string& name, const std::string& text, const std::string& why) {
    const std::string e = error_of(manifest(name, text));
    EXPECT_NE(e.find(why), std::string::npos) << e;
  };
  refused("unknown", axes + "formats = [\"lean\"]\n", "'lean' is not a formats set of");
  refused("own_set", axes + "formats = [\"chip\"]\n[formats.p.Pos]\nw = 37\n", "define none here");
  refused("and_base", axes + "base = \"x.toml\"\nformats = [\"chip\"]\n", "the base is that manifest's");
  const std::string seeds_name = fs::path(manifest("seeds", axes + "formats = [\"chip\"]\n")).filename().string();
  refused("chained", "[sweep]\nscenarios = [\"line_150mm\"]\nsets_from = \"" + seeds_name + "\"\n",
          "takes no sets from another");
}

}  // namespace
}  // namespace wf::host
