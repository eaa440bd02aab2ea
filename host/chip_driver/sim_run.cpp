// Scenario file -> simulated run (see sim_run.hpp for why this is a separate file).
#include "host/chip_driver/sim_run.hpp"

#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"

namespace wf::host {

using namespace wf::golden;  // this file converts golden run data for the chip

SimulatedRun simulate_file(const std::string& scenario_toml, std::size_t max_samples,
                           std::optional<std::uint64_t> seed) {
  const Scenario sc = load_scenario(scenario_toml);
  return {simulate(sc, seed.value_or(sc.info.seed), {}, max_samples), sc.capsule.has_magnet};
}

std::uint64_t scenario_seed(const std::string& scenario_toml) { return load_scenario(scenario_toml).info.seed; }

}  // namespace wf::host
