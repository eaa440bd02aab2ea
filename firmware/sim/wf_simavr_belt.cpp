// wf_simavr_belt ELF OUT_DIR: runs the belt image in simavr, writes the UART capture (uart.bin), the
// decoded belt.csv and the expected expected_belt.csv, and exits 0 only when both files are equal and
// the stream had no host-link errors. scripts/checks/40-firmware.sh runs it after the AVR build.
#include "host/link/stream_codec.hpp"
#include "firmware/sim/simavr_belt.hpp"
#include "golden/common/io/belt_csv.hpp"

#include <fmt/core.h>

#include <fstream>
#include <iterator>

int main(int argc, char** argv) {
  if (argc != 3) {
    fmt::print(stderr, "usage: wf_simavr_belt WF_BELT_SIM_ELF OUT_DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path out_dir = argv[2];
  fs::create_directories(out_dir);
  try {
    wf::fw::sim::SimavrRun run;
    run.elf = argv[1];
    const auto res = wf::fw::sim::run_belt_image(run);
    std::ofstream(out_dir / "uart.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(res.uart.data()), static_cast<std::streamsize>(res.uart.size()));
    wf::fw::CodecSettings cs;
    wf::fw::BeltStreamDecoder dec(cs);
    std::vector<wf::fw::DecodedBelt> got;
    dec.push(res.uart, got);
    std::vector<wf::golden::BeltSample> samples;
    for (const auto& d : got) samples.push_back(d.sample);
    const auto expected = wf::fw::sim::expected_belt_samples(cs);
    wf::golden::io::write_belt_csv(out_dir / "belt.csv", samples);
    wf::golden::io::write_belt_csv(out_dir / "expected_belt.csv", expected);
    std::ifstream a(out_dir / "belt.csv");
    std::ifstream b(out_dir / "expected_belt.csv");
    const std::string sa((std::istreambuf_iterator<char>(a)), {});
    const std::string sb((std::istreambuf_iterator<char>(b)), {});
    const auto& st = dec.stats();
    fmt::print("simavr: {:.3f} s simulated, halted={}, {} UART bytes, {} belt samples (expected {})\n",
               res.simulated_s, res.finished, res.uart.size(), samples.size(), expected.size());
    fmt::print("host link: crc {} cobs {} overflow {} dropped {}; radio (belt's count): ok {} crc {} "
               "frame {} lost {}\n",
               st.link.crc_errors, st.link.cobs_errors, st.link.overflows, st.dropped, st.radio.rx_ok,
               st.radio.crc_err, st.radio.frame_err, st.radio.lost);
    fmt::print("odometry: decoded dx total {} counts, table total {} counts\n", dec.total_dx(0),
               wf::fw::sim::table_total_dx());
    const bool host_clean = st.link.crc_errors + st.link.cobs_errors + st.link.overflows + st.dropped == 0;
    const bool ok = res.finished && sa == sb && host_clean && dec.total_dx(0) == wf::fw::sim::table_total_dx();
    fmt::print("{}: {} vs {}\n", ok ? "MATCH" : "MISMATCH", (out_dir / "belt.csv").string(),
               (out_dir / "expected_belt.csv").string());
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "wf_simavr_belt: {}\n", e.what());
    return 1;
  }
}
