#pragma once
// Simulating a scenario file for the fixed-point tools. Its own translation unit because
// golden/testbed/scenario.hpp and golden/common/config/config.hpp both define wf::golden::CapsuleSettings and
// cannot be included together.
#include "golden/common/records/samples.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace wf::host {

/// A simulated run and what the precision tools need to know about its scenario.
struct SimulatedRun {
  golden::RunData run;              ///< truth, belt and capsule samples
  bool has_magnet = false;  ///< the capsule carries the magnet (Method 2 applies)
};

/// Loads and simulates a scenario TOML with its own seed (or `seed` when given); simulates only the first
/// `max_samples` samples (0: all).
SimulatedRun simulate_file(const std::string& scenario_toml, std::size_t max_samples = 0,
                           std::optional<std::uint64_t> seed = std::nullopt);

/// The seed a scenario TOML names (`[scenario] seed`), read without simulating.
std::uint64_t scenario_seed(const std::string& scenario_toml);

}  // namespace wf::host
