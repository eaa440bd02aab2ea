#pragma once
// The world of a system run: a scenario simulated by the testbed (golden/testbed: motion, sensors, the
// RF link's draws), apart from system_model.cpp because golden/testbed/scenario.hpp and
// golden/common/config/config.hpp cannot be included together (both define wf::golden::CapsuleSettings).
#include "golden/common/records/samples.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace wf::host {

/// Loads `scenario_toml` and simulates it with `seed` (nullopt: the scenario's own). `lossless_link`
/// sets the scenario's RF link loss to zero first, so that every frame arrives. `progress` (may be
/// empty) is told the fraction done. Throws golden::ScenarioError for a bad scenario file.
golden::RunData simulate_world(const std::string& scenario_toml, std::optional<std::uint64_t> seed,
                               bool lossless_link, const std::function<void(double)>& progress = {});

}  // namespace wf::host
