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
  return read_format_overrides(reader.table("formats")).formats;
}

/// The knob overrides of the [formats] table of TOML text.
std::vector<KnobOverride> knob_overrides_of(const std::string& text) {
  const toml::table root = golden::parse_toml(text, "point.toml");
  golden::TomlReader reader(&root, "", std::make_shared<const std::string>("point.toml"));
  return read_format_overrides(reader.table("formats")).knobs;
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
  EXPECT_EQ(formats_def_text(base, formats_with_overrides({}, "point.toml"), chip_knobs()), base);
}

TEST(SweepFormatsPoint, OverridesChangeOnlyTheirFormats) {
  const auto set = formats_with_overrides(overrides_of("[formats.Pos]\nw = 44\n[formats.Dist]\nw = 40\n"
                                                       "[formats.Innov]\nquant = \"RND_CONV\"\n"),
                                          "point.toml");
  const std::string text = formats_def_text(chip_formats_def(), set, chip_knobs());
  EXPECT_NE(text.find("WF_FORMAT(Pos,         44,  8, 1, RND, SAT,"), std::string::npos) << text;
  EXPECT_NE(text.find("WF_FORMAT(Dist,        40,  6, 1, RND, SAT,"), std::string::npos);
  EXPECT_NE(text.find("WF_FORMAT(Innov,       28,  4, 1, RND_CONV, SAT,"), std::string::npos);
  EXPECT_NE(text.find("WF_FORMAT(Quat,        28,  2, 1, RND, SAT,"), std::string::npos);
}

TEST(SweepFormatsPoint, ABrokenRuleIsRefusedNamingTheRule) {
  // One integer bit more for Quat: one fraction bit less than Unit, which the AHRS adds unshifted.
  const std::string msg =
      error_of([] { formats_with_overrides(overrides_of("[formats.Quat]\ni = 3\n"), "point.toml"); });
  EXPECT_NE(msg.find("point.toml: the formats break a rule"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Quat.F (25) must equal Unit.F (26)"), std::string::npos) << msg;
}

TEST(SweepFormatsPoint, BadOverridesNameTheLineAndKey) {
  EXPECT_NE(error_of([] { overrides_of("[formats.Quaternion]\nw = 30\n"); }).find("point.toml:1"), std::string::npos);
  EXPECT_NE(error_of([] { overrides_of("[formats.Quat]\nwidth = 30\n"); }).find("point.toml:2"), std::string::npos);
  EXPECT_NE(error_of([] { overrides_of("[formats.Quat]\nw = 65\n"); }).find("formats.Quat.w"), std::string::npos);
  EXPECT_NE(error_of([] { overrides_of("[formats.Quat]\novf = \"WRAP\"\n"); }).find("never wraps"), std::string::npos);
  EXPECT_NE(error_of([] { overrides_of("[formats.Quat]\nquant = \"ROUND\"\n"); }).find("quantization mode"),
            std::string::npos);
}

TEST(SweepFormatsPoint, AWidthTheRtlCannotHoldIsRefusedNamingTheRule) {
  // The AHRS normalization takes the quaternion as a 32-bit word.
  const std::string msg =
      error_of([] { formats_with_overrides(overrides_of("[formats.Quat]\nw = 40\ni = 10\n"), "point.toml"); });
  EXPECT_NE(msg.find("point.toml: the formats break a width rule"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Quat.W = 40"), std::string::npos) << msg;
}

TEST(SweepFormatsPoint, KnobsAreReadWrittenAndRangeChecked) {
  const auto knobs = knobs_with_overrides(knob_overrides_of("[formats]\nisqrt_newton_steps = 3\n"), "point.toml");
  const std::string text = formats_def_text(chip_formats_def(), formats_with_overrides({}, "point.toml"), knobs);
  EXPECT_NE(text.find("WF_KNOB(IsqrtNewtonSteps, 3, 1, 4,"), std::string::npos) << text;
  EXPECT_NE(text.find("WF_KNOB(MulSpareBits,     0, 0, 4,"), std::string::npos) << text;
  // A knob and format overrides in one table.
  EXPECT_EQ(knob_overrides_of("[formats]\nmul_spare_bits = 1\n[formats.Pos]\nw = 44\n").at(0).name, "MulSpareBits");
  const std::string range = error_of([] { knob_overrides_of("[formats]\nisqrt_newton_steps = 7\n"); });
  EXPECT_NE(range.find("point.toml:2"), std::string::npos) << range;
  EXPECT_NE(range.find("isqrt_newton_steps"), std::string::npos) << range;
  EXPECT_NE(error_of([] { knobs_with_overrides({{"IsqrtNewtonSteps", 0}}, "point.toml"); }).find("outside 1 .. 4"),
            std::string::npos);
  EXPECT_NE(error_of([] { knobs_with_overrides({{"NewtonSteps", 2}}, "point.toml"); }).find("no knob named"),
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
