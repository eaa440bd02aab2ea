#pragma once
// Loading the configuration: the defaults of golden/common/config/thesis.toml (compiled in), then override
// files (--config, --calibration). Every error names the file, the line and the key.
#include "golden/common/config/config.hpp"

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace wf::golden {

/// A configuration file that cannot be used: message is "FILE:LINE: [section] key: what is wrong".
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The text of golden/common/config/thesis.toml as compiled into the library.
std::string_view thesis_toml_text();

/// The thesis defaults: golden/common/config/thesis.toml parsed strictly (every key must be present).
Config default_config();

/// Applies the keys of a TOML text onto `config` (keys may be missing). `source` names it in errors.
/// `require_all` makes a missing key an error too. Throws ConfigError.
void apply_config_text(Config& config, std::string_view text, const std::string& source,
                       bool require_all = false);

/// Reads a TOML file and applies it onto `config` (see apply_config_text). Throws ConfigError.
void apply_config_file(Config& config, const std::string& path);

/// Defaults, then the optional --config file, then the optional --calibration file (empty = none).
Config load_config(const std::string& config_path, const std::string& calibration_path);

/// The [calibration] section as TOML text, loadable by apply_config_text (what `calibrate` writes), with the
/// device it was fitted on when known.
std::string calibration_to_toml(const CalibrationConfig& calibration);

/// Why a calibration of device `calibration_device_seed` must not be applied to a run of device
/// `run_device_seed` (meta.json's device_seed): empty when it may, i.e. they agree or either is unknown. A
/// sensor's fixed errors are the device's (docs/testbed.md), so a calibration corrects its own device only.
std::string calibration_device_mismatch(std::optional<std::uint64_t> calibration_device_seed,
                                        std::optional<std::uint64_t> run_device_seed);

}  // namespace wf::golden
