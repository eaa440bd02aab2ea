// The localizer table: a function-local static, filled by explicit registration calls.
#include "golden/algorithms/localize/registry.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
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
  table()[key] = LocalizerEntry{std::move(method), std::move(arith), std::move(description), std::move(fn), {}};
}

void register_live_localizer(std::string method, LiveLocalizerFactory factory, std::string description) {
  auto key = std::make_pair(method, std::string(kLiveArith));
  table()[key] = LocalizerEntry{std::move(method), kLiveArith, std::move(description), {}, std::move(factory)};
}

std::unique_ptr<LiveLocalizer> make_live_localizer(const std::string& method) {
  if (const LocalizerEntry* e = find_localizer(method, kLiveArith); e && e->live) return e->live();
  std::string known;
  for (const auto& n : live_localizer_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown live localizer '" + method + "' (known: " + (known.empty() ? "none" : known) +
                              ")");
}

std::vector<std::string> live_localizer_names() {
  std::vector<std::string> names;
  for (const auto& [key, entry] : table())
    if (entry.live) names.push_back(entry.method);
  return names;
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
