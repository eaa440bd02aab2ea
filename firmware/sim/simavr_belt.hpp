#pragma once
// Runs the belt's simavr image (firmware/avr/main_belt_sim.c) under libsimavr, captures the raw bytes
// of its USART1, and says what a correct stream must decode to, from the same table the image replays.
#include "host/link/stream_codec.hpp"
#include "golden/common/records/samples.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace wf::fw::sim {

/// Settings of one simulated run.
struct SimavrRun {
  std::filesystem::path elf;          ///< wf_belt_sim.elf
  double max_seconds = 10.0;          ///< simulated-time limit, s (the table lasts 2.4 s)
  std::uint32_t cpu_hz = 16000000;    ///< core clock, Hz (the image's F_CPU)
};

/// What came out of a run.
struct SimavrResult {
  std::vector<std::uint8_t> uart;     ///< every byte the firmware sent on USART1
  double simulated_s = 0.0;           ///< simulated time at the end, s
  bool finished = false;              ///< the image halted by itself (not the time limit)
};

/// Loads and runs the image; throws std::runtime_error when the ELF cannot be loaded or the core crashes.
SimavrResult run_belt_image(const SimavrRun& run);

/// The belt samples the image must produce: magnetometers straight from the table, camera counts as
/// the host rebuilds them from cumulative counters given which capsule frames the image's link drops.
std::vector<golden::BeltSample> expected_belt_samples(const CodecSettings& settings);

/// Sum of the table's camera-0 dx counts (the exact odometry the stream must give).
std::int64_t table_total_dx();

}  // namespace wf::fw::sim
