#pragma once
// Starting the sweep's programs (GNU parallel, sbatch, cmake, the sign-off script) and waiting for them.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wf::host {

/// True when `program` is found on PATH.
bool on_path(std::string_view program);

/// Runs argv (argv[0] looked up on PATH) and waits; returns its exit code (128 + signal when killed).
/// `env` is added to this process's environment (NAME, value); a non-empty `log` receives the program's
/// stdout and stderr (created or truncated), else it shares this process's. Throws std::runtime_error
/// when the program cannot be started.
int run_program(const std::vector<std::string>& args, const std::vector<std::pair<std::string, std::string>>& env = {},
                const std::filesystem::path& log = {});

}  // namespace wf::host
