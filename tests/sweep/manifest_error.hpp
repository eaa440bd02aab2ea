#pragma once
// The sweep tests' reading of a manifest that must be refused.
#include "golden/testbed/scenario_error.hpp"
#include "host/sweep/manifest.hpp"

#include <string>

namespace wf::host::sweep_test {

/// The message of the ScenarioError reading `file` throws ("" when none).
inline std::string error_of(const std::string& file) {
  try {
    (void)read_manifest(file);
  } catch (const golden::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace wf::host::sweep_test
