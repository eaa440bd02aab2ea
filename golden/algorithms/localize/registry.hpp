#pragma once
// Registry of localization methods: the batch localizers of `wcefuse localize --method M --arith A` and
// the live ones of `wcefuse capture --localize M` (arith "live"), in one table. Each method library
// provides one explicit registration function (e.g. register_method1_localizers()) and cli/localizers.cpp
// calls them all; no static initializers, so nothing is dropped when linking static libraries.
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace wf::golden {

/// Options of one localize call beyond the configuration.
struct LocalizeOptions {
  std::string method;           ///< method name as given on the command line
  std::string arith = "float";  ///< "float", "fixed" or "rtl"
  std::string run_dir;          ///< run directory (for methods that need more files), may be empty
  bool quiet = false;           ///< no progress output on stderr
  /// Where a localizer may add one-line notes about its run (e.g. how often the AHRS rejected the
  /// magnetometer), printed by `wcefuse localize`; null: nobody listens.
  std::vector<std::string>* notes = nullptr;
};

/// A localization method: run data + configuration -> estimated track.
using LocalizeFn = std::function<std::vector<TrackSample>(const RunData&, const Config&, const LocalizeOptions&)>;

/// A localizer that runs while belt samples arrive: fed every sample in order, asked for its position now
/// and then.
class LiveLocalizer {
 public:
  virtual ~LiveLocalizer() = default;
  /// Takes the next belt sample (a stand-in for a lost sample carries no camera counts).
  virtual void update(const BeltSample& sample) = 0;
  /// The current position, as one short human-readable text with units.
  virtual std::string describe() const = 0;
};

/// Makes a fresh live localizer.
using LiveLocalizerFactory = std::function<std::unique_ptr<LiveLocalizer>()>;

/// The arith name under which live localizers are registered.
inline constexpr const char* kLiveArith = "live";

/// One registered method: a batch localizer (`fn`) or, for arith kLiveArith, a live one (`live`).
struct LocalizerEntry {
  std::string method;       ///< e.g. "odometry-imu"
  std::string arith;        ///< "float", "fixed", "rtl" or "live"
  std::string description;  ///< one line for --help
  LocalizeFn fn;            ///< batch localizer (empty for a live entry)
  LiveLocalizerFactory live;  ///< live localizer factory (empty for a batch entry)
};

/// Registers (or replaces) the localizer of (method, arith).
void register_localizer(std::string method, std::string arith, LocalizeFn fn, std::string description = {});

/// Registers (or replaces) the live localizer `method` (arith kLiveArith).
void register_live_localizer(std::string method, LiveLocalizerFactory factory, std::string description = {});

/// A fresh live localizer `method`; throws std::invalid_argument listing the registered live methods.
std::unique_ptr<LiveLocalizer> make_live_localizer(const std::string& method);

/// Names of every registered live localizer, sorted.
std::vector<std::string> live_localizer_names();

/// The localizer of (method, arith), or nullptr.
const LocalizerEntry* find_localizer(const std::string& method, const std::string& arith);

/// All registered localizers (batch and live), sorted by method then arith.
std::vector<LocalizerEntry> registered_localizers();

}  // namespace wf::golden
