#pragma once
// The simulated testbed: runs a scenario and produces what a run directory holds (truth, belt and
// capsule samples). Same scenario and seed give identical results on every machine.
#include "golden/common/records/samples.hpp"
#include "golden/testbed/scenario.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>

namespace wf::golden {

/// Called now and then with the fraction done (0..1).
using ProgressFn = std::function<void(double fraction)>;

/// Simulates `scenario` with `seed`; `progress` (may be empty) is told how far it got. `max_samples` > 0
/// stops after that many samples: they equal the whole run's first ones (nothing drawn before the sample
/// loop depends on the run's length), at that share of the cost.
RunData simulate(const Scenario& scenario, std::uint64_t seed, const ProgressFn& progress = {},
                 std::size_t max_samples = 0);

/// Simulates with the scenario's own seed.
RunData simulate(const Scenario& scenario);

}  // namespace wf::golden
