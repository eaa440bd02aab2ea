// Scenario file -> simulated world (see world.hpp for why this is its own file).
#include "host/system/world.hpp"

#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"

#include <algorithm>

namespace wf::host {

golden::RunData simulate_world(const std::string& scenario_toml, std::optional<std::uint64_t> seed,
                               bool lossless_link, const std::function<void(double)>& progress) {
  golden::Scenario sc = golden::load_scenario(scenario_toml);
  if (lossless_link) {
    std::fill(sc.link.table_loss.begin(), sc.link.table_loss.end(), 0.0);
    sc.link.extra_loss = 0.0;
  }
  return golden::simulate(sc, seed.value_or(sc.info.seed), progress);
}

}  // namespace wf::host
