#pragma once
// Which device a calibration belongs to. A sensor's fixed errors are the device's, so `wcefuse calibrate`
// names the device seed of the run it fitted (`[calibration] device_seed`, docs/config.md), and a
// calibration is refused on a run of another device (docs/cli.md, "calibrate"; docs/testbed.md).
// The key names the corrections' device and is none of them, so it lives beside Config, not in it.
#include "golden/common/config/config.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace wf::golden {

/// The `[calibration] device_seed` of a settings text (none when it names none). `source` names it in
/// errors; throws ConfigError (file, line, key) on bad TOML or a value that is not an integer >= 0.
std::optional<std::uint64_t> calibration_device_seed_of_text(std::string_view text, const std::string& source);

/// The device the settings layers name: --config, then --calibration (the later file wins; an empty path is
/// no file). Throws ConfigError as load_config does.
std::optional<std::uint64_t> settings_device_seed(const std::string& config_path, const std::string& calibration_path);

/// calibration_to_toml(calibration) naming the device it was fitted on, when known.
std::string calibration_to_toml(const CalibrationConfig& calibration, std::optional<std::uint64_t> device_seed);

/// Why a calibration of device `calibration_device_seed` must not be applied to a run of device
/// `run_device_seed` (meta.json's device_seed): empty when it may, i.e. they agree or either is unknown.
std::string calibration_device_mismatch(std::optional<std::uint64_t> calibration_device_seed,
                                        std::optional<std::uint64_t> run_device_seed);

}  // namespace wf::golden
