#pragma once
// Runs the built `wcefuse` as a user would (own process, own stdout and stderr) and snapshots folders,
// for the robustness and kill tests: a damaged input must give a non-zero exit, a message naming the
// file and the place, and leave every output file as it was.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

extern char** environ;

namespace wf::test {

/// What one run of the tool gave.
struct ToolResult {
  int rc = -1;         ///< exit code (128 + signal when killed)
  std::string out;     ///< stdout
  std::string err;     ///< stderr
};

/// Whole file as bytes ("" when it does not exist).
inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Writes bytes to a file (replacing it).
inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

/// Starts `wcefuse args...` in the background with stdout/stderr to files in `log_dir`; returns its pid.
inline pid_t start_tool(const std::vector<std::string>& args, const std::filesystem::path& log_dir) {
  const std::string tool = std::string(WF_WCEFUSE_DIR) + "/wcefuse";
  std::vector<std::string> argv_s = {tool};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string out = (log_dir / "stdout.txt").string();
  const std::string err = (log_dir / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, tool.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

/// Waits for a started tool and collects its result.
inline ToolResult wait_tool(pid_t pid, const std::filesystem::path& log_dir) {
  ToolResult r;
  int status = 0;
  if (pid > 0 && waitpid(pid, &status, 0) == pid) {
    r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  r.out = read_bytes(log_dir / "stdout.txt");
  r.err = read_bytes(log_dir / "stderr.txt");
  return r;
}

/// Runs `wcefuse args...` to completion; logs go to `log_dir`.
inline ToolResult run_tool(const std::vector<std::string>& args, const std::filesystem::path& log_dir) {
  return wait_tool(start_tool(args, log_dir), log_dir);
}

/// Every regular file under `dir` (relative path -> bytes): what "no output file changed" compares.
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec)) {
    if (e.is_regular_file()) files[std::filesystem::relative(e.path(), dir).string()] = read_bytes(e.path());
  }
  return files;
}

}  // namespace wf::test
