#pragma once
// Registry of localization methods for `wcefuse localize --method M --arith A`. Each method library
// provides one explicit registration function (e.g. register_method1_localizers()) and cli/localizers.cpp
// calls them all; no static initializers, so nothing is dropped when linking static libraries.
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"

#include <functional>
#include <string>
#include <vector>

namespace wf::golden {

/// Options of one localize call beyond the configuration.
struct LocalizeOptions {
  std::string method;           ///< method name as given on the command line
  std::string arith = "float";  ///< "float", "fixed" or "rtl"
  std::string run_dir;          ///< run directory (for methods that need more files), may be empty
  bool quiet = false;           ///< no progress output on stderr
};

/// A localization method: run data + configuration -> estimated track.
using LocalizeFn = std::function<std::vector<TrackSample>(const RunData&, const Config&, const LocalizeOptions&)>;

/// One registered method.
struct LocalizerEntry {
  std::string method;       ///< e.g. "odometry-imu"
  std::string arith;        ///< "float", "fixed" or "rtl"
  std::string description;  ///< one line for --help
  LocalizeFn fn;
};

/// Registers (or replaces) the localizer of (method, arith).
void register_localizer(std::string method, std::string arith, LocalizeFn fn, std::string description = {});

/// The localizer of (method, arith), or nullptr.
const LocalizerEntry* find_localizer(const std::string& method, const std::string& arith);

/// All registered localizers, sorted by method then arith.
std::vector<LocalizerEntry> registered_localizers();

}  // namespace wf::golden
