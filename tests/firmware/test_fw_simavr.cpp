// The belt's simavr image decodes to exactly the table it replays. Needs the AVR build
// (build-avr/bin/wf_belt_sim.elf, or WF_BELT_SIM_ELF); skipped when that image is absent.
#include "host/link/stream_codec.hpp"
#include "firmware/sim/simavr_belt.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

// libsimavr keeps a few allocations (IRQ names, symbol tables) past avr_terminate; they are its own.
extern "C" const char* __lsan_default_suppressions() { return "leak:libsimavr"; }

namespace {

std::filesystem::path sim_elf() {
  if (const char* env = std::getenv("WF_BELT_SIM_ELF")) return env;
  return "build-avr/bin/wf_belt_sim.elf";
}

TEST(Simavr, BeltImageStreamDecodesToTheTable) {
  const auto elf = sim_elf();
  if (!std::filesystem::exists(elf)) GTEST_SKIP() << "no " << elf << " (run the avr preset build)";
  wf::fw::sim::SimavrRun run;
  run.elf = elf;
  const auto res = wf::fw::sim::run_belt_image(run);
  EXPECT_TRUE(res.finished);
  wf::fw::CodecSettings cs;
  wf::fw::BeltStreamDecoder dec(cs);
  std::vector<wf::fw::DecodedBelt> got;
  dec.push(res.uart, got);
  const auto want = wf::fw::sim::expected_belt_samples(cs);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(got[i].sample.b_T.size(), want[i].b_T.size());
    for (std::size_t m = 0; m < want[i].b_T.size(); ++m) {
      EXPECT_EQ(got[i].sample.b_T[m], want[i].b_T[m]) << "row " << i << " sensor " << m;
    }
    EXPECT_EQ(got[i].sample.cameras[0].dx, want[i].cameras[0].dx) << "row " << i;
    EXPECT_EQ(got[i].sample.cameras[0].dy, want[i].cameras[0].dy) << "row " << i;
  }
  EXPECT_EQ(dec.total_dx(0), wf::fw::sim::table_total_dx());
  EXPECT_EQ(dec.stats().link.crc_errors + dec.stats().link.cobs_errors + dec.stats().dropped, 0u);
  EXPECT_GT(dec.stats().radio.lost, 0u);  // the image's link drops every 5th capsule frame
  EXPECT_GT(dec.stats().radio.frame_err, 0u);  // and prefixes garbage to every 7th
}

}  // namespace
