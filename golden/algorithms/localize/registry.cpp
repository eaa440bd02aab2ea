// The localizer table: a function-local static, filled by explicit registration calls.
#include "golden/algorithms/localize/registry.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace wf::golden {
namespace {

std::map<std::pair<std::string, std::string>, LocalizerEntry>& table() {
  static std::map<std::pair<std::string, std::string>, LocalizerEntry> entries;
  return entries;
}

}  // namespace

void register_localizer(std::string method, std::string arith, LocalizeFn fn, std::string description) {
  auto key = std::make_pair(method, arith);
  table()[key] = LocalizerEntry{std::move(method), std::move(arith), std::move(description), std::move(fn)};
}

const LocalizerEntry* find_localizer(const std::string& method, const std::string& arith) {
  const auto it = table().find({method, arith});
  return it == table().end() ? nullptr : &it->second;
}

std::vector<LocalizerEntry> registered_localizers() {
  std::vector<LocalizerEntry> out;
  for (const auto& [key, entry] : table()) out.push_back(entry);
  return out;
}

}  // namespace wf::golden
