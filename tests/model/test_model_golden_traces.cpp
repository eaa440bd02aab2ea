// Golden traces: checks each trace of golden/traces/ against the SHA-256 manifest and replays its inputs and
// registers through the model, which must reproduce every output field of every record. A deliberate arithmetic change regenerates them: WF_REGENERATE_TRACES=1 bin/test_model_golden_traces
// (run from the repository root), then review and commit golden/traces/.
#include "host/chip_driver/golden_traces.hpp"
#include "golden/common/io/sha256.hpp"
#include "model/datapath/datapath.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace wf::host {
namespace {

const char* kDir = "golden/traces/";

std::map<std::string, std::string> read_manifest() {
  std::map<std::string, std::string> m;
  std::ifstream in(std::string(kDir) + "MANIFEST.sha256");
  std::string sum, file;
  while (in >> sum >> file) m[file] = sum;
  return m;
}

TEST(ModelGoldenTraces, ModelReproducesEveryCheckedInTraceBitForBit) {
  if (std::getenv("WF_REGENERATE_TRACES") != nullptr) {
    std::ostringstream manifest;
    for (const std::string& name : golden_trace_names()) {
      const std::string text = golden_trace_csv(name);
      std::ofstream(std::string(kDir) + name + ".csv", std::ios::binary) << text;
      manifest << golden::io::sha256_hex(text) << "  " << name << ".csv\n";
    }
    std::ofstream(std::string(kDir) + "MANIFEST.sha256") << manifest.str();
  }
  const auto sums = read_manifest();
  ASSERT_EQ(sums.size(), golden_trace_names().size()) << "run from the repository root";
  std::size_t total = 0;
  for (const auto& [file, sum] : sums) {
    std::ifstream in(std::string(kDir) + file, std::ios::binary);
    ASSERT_TRUE(in) << file;
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    total += text.size();
    EXPECT_EQ(golden::io::sha256_hex(text), sum) << file << " does not match MANIFEST.sha256";
    std::istringstream is(text);
    const model::Trace t = model::read_trace_csv(is);
    model::Datapath chip;
    chip.load_regs(t.regs);
    chip.reset_state();
    for (std::size_t k = 0; k < t.records.size(); ++k) {
      const model::ChipOutput out = chip.step(t.records[k].in);
      ASSERT_EQ(model::flatten({t.records[k].in, out}), model::flatten(t.records[k]))
          << file << " record " << k << ": the model's arithmetic changed; regenerate deliberately";
    }
  }
  EXPECT_LT(total, 1000000u) << "golden traces must stay under 1 MB together";
}

}  // namespace
}  // namespace wf::host
