// The vector generator (host/vectors, docs/chip-pins.md "Vector files"): cycle counts of a trace's set,
// the streamed hex files equal the in-memory set, the STIL macros expand to the same cycles, and the
// model-driven corner script reads back clamped values, refuses unmapped addresses and resets.
#include "golden/common/io/sha256.hpp"
#include "host/chip_driver/run_trace.hpp"
#include "host/vectors/coverage.hpp"
#include "host/vectors/model_script.hpp"
#include "host/vectors/pin_vectors.hpp"
#include "host/vectors/vector_files.hpp"
#include "model/datapath/registers.hpp"
#include "model/formats/chip_pins.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using wf::host::VectorSettings;
using wf::host::VectorStep;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

wf::model::Trace corners() { return wf::host::read_trace_file("golden/traces/corners.csv"); }

TEST(VectorGenerator, CyclesOfAThreeSampleSet) {
  VectorSettings s;
  s.max_samples = 3;
  const wf::host::VectorSet v = wf::host::build_vectors(corners(), s);
  EXPECT_EQ(v.counts.samples, 3u);
  EXPECT_EQ(v.cycles.size(), v.counts.cycles);
  // Reset (4) and CS gap (2 SCK phases); a write of 6 bytes and a read-back of 6 bytes per register; per sample
  // WriteIn (1 + 55 bytes), the wait, ReadOut (1 + 58 bytes; the records' sizes follow the formats: record_bytes);
  // every transaction ends with one SCK phase
  // of SCK low and the CS gap. An SCK phase is model::kClkPerSckHalf cycles.
  const auto half = static_cast<std::size_t>(wf::model::kClkPerSckHalf);
  const std::size_t per_byte = 8 * 2 * half;
  const std::size_t tail = half + 2 * half;
  const auto regs = static_cast<std::size_t>(wf::model::kRegCount);
  const std::size_t program = 4 + 2 * half + 2 * regs * (6 * per_byte + tail);
  EXPECT_EQ(v.counts.program_cycles, program);
  const auto in_bytes = static_cast<std::size_t>(wf::model::record_bytes(false));
  const auto out_bytes = static_cast<std::size_t>(wf::model::record_bytes(true));
  EXPECT_EQ(in_bytes, 55u);  // the input record's formats are the sensors' and the host's, not the datapath's
  EXPECT_EQ(v.counts.cycles, program + 3 * ((1 + in_bytes + 1 + out_bytes) * per_byte + 2 * tail + 400));
  EXPECT_EQ(v.counts.transactions, 2u * regs + 2u * 3u);
}

TEST(VectorGenerator, StreamedFilesEqualTheSetInMemory) {
  VectorSettings s;
  s.max_samples = 2;
  const wf::model::Trace t = corners();
  const wf::host::VectorSet v = wf::host::build_vectors(t, s);
  const auto dir = std::filesystem::temp_directory_path() / "wf_test_vectors_generator";
  std::filesystem::remove_all(dir);
  wf::host::VectorProvenance p;
  p.trace_path = "corners.csv";
  {
    wf::host::VectorFileWriter w(dir, s, p);
    const auto c = wf::host::generate_vectors(wf::host::trace_script(t, s), s, w);
    EXPECT_EQ(c.cycles, v.counts.cycles);
    w.finish(c);
  }
  // vectors.hex encoded here independently, cycle by cycle: uncompared cycles of equal inputs gather
  // into a run; a compared cycle with the same inputs ends it (compared after the run's last cycle);
  // at most 16 cycles per word of three hex digits (length - 1, mask << 2 | expect, inputs).
  std::string hex;
  std::size_t words = 0;
  const auto word = [&](std::size_t n, unsigned out, unsigned in) {
    hex += "0123456789abcdef"[n - 1];
    hex += "0123456789abcdef"[out];
    hex += "0123456789abcdef"[in];
    hex += '\n';
    ++words;
  };
  std::size_t pending = 0;
  unsigned pending_in = 0;
  for (const auto& c : v.cycles) {
    if (pending > 0 && (c.in != pending_in || pending == 16)) {
      word(pending, 0, pending_in);
      pending = 0;
    }
    pending_in = c.in;
    ++pending;
    if (c.mask != 0) {
      word(pending, static_cast<unsigned>((c.mask << 2) | c.expect), c.in);
      pending = 0;
    }
  }
  if (pending > 0) word(pending, 0, pending_in);
  EXPECT_LT(words, v.cycles.size() / 3);  // an SPI bit is 2 words for 2 SCK phases
  EXPECT_EQ(slurp(dir / "vectors.hex"), hex);
  const std::string stil = slurp(dir / "vectors.stil");
  EXPECT_NE(stil.find("MacroDefs {"), std::string::npos);
  EXPECT_NE(stil.find("  M b"), std::string::npos);
  const std::string manifest = slurp(dir / "manifest.json");
  EXPECT_NE(manifest.find(wf::golden::io::sha256_hex(hex)), std::string::npos);
  EXPECT_NE(manifest.find("\"hex_words\": " + std::to_string(words)), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(VectorGenerator, CornerScriptClampsRefusesAndResets) {
  wf::host::ModelStream base;
  base.inputs.resize(4);
  for (auto& in : base.inputs) in.accel = {0, 0, 16384};
  wf::host::ScriptReach reach;
  const wf::host::ModelStream corner = wf::host::corner_stream(base);
  EXPECT_GT(corner.inputs.size(), base.inputs.size());  // the register-extremes segments follow
  const auto script = wf::host::model_script(corner, &reach);
  EXPECT_GT(reach.regs_clampable, 0);
  EXPECT_EQ(reach.regs_clamped, reach.regs_clampable);
  EXPECT_EQ(reach.refused, 2);
  EXPECT_EQ(reach.pin_resets, 1);
  std::size_t samples = 0;
  bool refused_read = false;
  for (const VectorStep& st : script) {
    samples += st.kind == VectorStep::Kind::kSample;
    refused_read |= st.kind == VectorStep::Kind::kReadReg && st.refused;
  }
  EXPECT_EQ(samples, corner.inputs.size());
  EXPECT_TRUE(refused_read);
  const auto cov = wf::host::status_coverage(script);
  EXPECT_NE(std::find(cov.sticky_seen.begin(), cov.sticky_seen.end(), "RegClamp"), cov.sticky_seen.end());
  std::printf("%s\n", wf::host::coverage_line(cov).c_str());
  // Around a still base, the corner segments reach every bit but two, which the co-simulation's directed
  // stream (the base `wcefuse vectors --corners` uses) brings: a zero vector and a gyroscope over-range.
  // AccRecovery and MagRecovery come from the rejection segment.
  EXPECT_EQ(cov.sticky_missed, std::vector<std::string>{"ZeroNorm"});
  EXPECT_EQ(cov.live_missed, std::vector<std::string>{"RateRecovery"});
}

}  // namespace
