#pragma once
// The error a scenario file that cannot be used raises.
#include <stdexcept>

namespace wf::golden {

/// A scenario file that cannot be used: message is "FILE:LINE: key 'a.b': what is wrong".
struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace wf::golden
