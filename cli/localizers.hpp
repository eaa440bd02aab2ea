#pragma once
// Registration of every localization method with golden/algorithms/localize (cli/localizers.cpp).

namespace wf::cli {

/// Calls each method library's registration function once (idempotent).
void register_all_localizers();

}  // namespace wf::cli
