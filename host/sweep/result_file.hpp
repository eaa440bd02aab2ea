#pragma once
// Reading a job's result file (a point's, DIR/points/<id>.json, or a sign-off's, DIR/signoff/<hash>.json):
// one rule for what counts as that job's complete result. Included by the sweep's sources only.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <optional>

namespace wf::host {

/// The result `take(json)` builds from `file`, or nullopt when the file is absent, is not a JSON object,
/// does not carry `axes` (each key with the same value: another job's result) or lacks a field `take`
/// reads (a JSON error: not a complete result).
template <class Take>
auto read_result_file(const std::filesystem::path& file, const nlohmann::ordered_json& axes, Take&& take)
    -> std::optional<decltype(take(axes))> {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  for (auto it = axes.begin(); it != axes.end(); ++it) {
    if (!j.contains(it.key()) || j.at(it.key()) != it.value()) return std::nullopt;
  }
  try {
    return take(j);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace wf::host
