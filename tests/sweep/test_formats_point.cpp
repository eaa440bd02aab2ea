// A sweep point's formats: reading [formats.NAME] overrides, the datapath's format rules, and the
// formats-set file (run from the repository root: reads model/formats/formats.def).
#include "host/sweep/formats_point.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>

namespace wf::host {
namespace {

std::string chip_formats_def() {
  std::ifstream in("model/formats/formats.def");
  EXPECT_TRUE(in) << "run from the repository root";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The overrides of the [formats] table of TOML text, as the sweep reads them.
std::vector<FormatOverride> overrides_of(const std::string& text) {
  const toml::table root = golden::parse_toml(text, "point.toml");
  golden::TomlReader reader(&root, "", std::make_shared<const std::string>("point.toml"));
  return read_format_overrides(reader.table("formats"));
}

/// The message of the ScenarioError that f throws ("" when it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const golden::ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepFormatsPoint, NoOverridesWritesTheChipsFormatsBack) {
  const std::string base = chip_formats_def();
  EXPECT_EQ(formats_def_text(base, formats_with_overrides({}, "point.toml")), base);
}

TEST(SweepFormatsPoint, OverridesChangeOnlyTheirFormats) {
  const auto set = formats_with_overrides(overrides_of("[formats.Pos]\nw = 44\n[formats.Dist]\nw = 44\n"
                                                       "[formats.Innov]\nquant = \"RND_CONV\"\n"),
                                          "point.toml");
  const std::string text = formats_def_text(chip_formats_def(), set);
  EXPECT_NE(text.find("WF_FORMAT(Pos,         44, 14, 1, RND, SAT,"), std::string::npos) << text;
  EXPECT_NE(text.find("WF_FORMAT(Dist,        44, 14, 1, RND, SAT,"), std::string::npos);
  EXPECT_NE(text.find("WF_FORMAT(Innov,       32,  4, 1, RND_CONV, SAT,"), std::string::npos);
  EXPECT_NE(text.find("WF_FORMAT(Quat,        32,  2, 1, RND, SAT,"), std::string::npos);
}

TEST(SweepFormatsPoint, ABrokenRuleIsRefusedNamingTheRule) {
  // One integer bit more for Quat: one fraction bit less than Unit, which the AHRS adds unshifted.
  const std::string msg =
      error_of([] { formats_with_overrides(overrides_of("[formats.Quat]\ni = 3\n"), "point.toml"); });
  EXPECT_NE(msg.find("point.toml: the formats break a rule"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Quat.F (29) must equal Unit.F (30)"), std::string::npos) << msg;
}

TEST(SweepFormatsPoint, BadOverridesNameTheLineAndKey) {
  EXPECT_NE(error_of([] { overrides_of("[formats.Quaternion]\nw = 30\n"); }).find("point.toml:1"), std::string::npos);
  EXPECT_NE(error_of([] { overrides_of("[formats.Quat]\nwidth = 30\n"); }).find("point.toml:2"), std::string::npos);
  EXPECT_NE(error_of([] { overrides_of("[formats.Quat]\nw = 65\n"); }).find("formats.Quat.w"), std::string::npos);
  EXPECT_NE(error_of([] { overrides_of("[formats.Quat]\novf = \"WRAP\"\n"); }).find("never wraps"), std::string::npos);
  EXPECT_NE(error_of([] { overrides_of("[formats.Quat]\nquant = \"ROUND\"\n"); }).find("quantization mode"),
            std::string::npos);
}

// Overrides built by a caller other than the TOML reader (which refuses unknown names at their line).
TEST(SweepFormatsPoint, AnOverrideOfNoFormatIsRefused) {
  FormatOverride unknown;
  unknown.name = "Quaternion";
  unknown.w = 30;
  const std::string msg = error_of([&] { formats_with_overrides({unknown}, "point.toml"); });
  EXPECT_NE(msg.find("point.toml: no format named 'Quaternion'"), std::string::npos) << msg;
}

}  // namespace
}  // namespace wf::host
