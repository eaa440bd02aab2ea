// Registry of live estimators and the built-in odometry.
#include "host/link/live_localizer.hpp"

#include <fmt/core.h>

#include <map>
#include <mutex>
#include <stdexcept>

namespace wf::fw {

namespace {

/// Registered methods; "odometry" is always there.
std::map<std::string, LiveLocalizerFactory>& registry() {
  static std::map<std::string, LiveLocalizerFactory> r{
      {"odometry", [] { return std::make_unique<OdometryLocalizer>(); }}};
  return r;
}

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void register_live_localizer(const std::string& name, LiveLocalizerFactory factory) {
  const std::lock_guard lock(registry_mutex());
  registry()[name] = std::move(factory);
}

std::unique_ptr<LiveLocalizer> make_live_localizer(const std::string& name) {
  const std::lock_guard lock(registry_mutex());
  const auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& [n, f] : registry()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown live localizer '" + name + "' (known: " + known + ")");
  }
  return it->second();
}

std::vector<std::string> live_localizer_names() {
  const std::lock_guard lock(registry_mutex());
  std::vector<std::string> names;
  for (const auto& [n, f] : registry()) names.push_back(n);
  return names;
}

void OdometryLocalizer::update(const DecodedBelt& sample) {
  if (s_.camera < sample.sample.cameras.size()) counts_ += sample.sample.cameras[s_.camera].dx;
}

std::string OdometryLocalizer::describe() const {
  return fmt::format("odometry {:.1f} mm ({} counts)", distance_m() * golden::units::kMmPerM, counts_);
}

}  // namespace wf::fw
