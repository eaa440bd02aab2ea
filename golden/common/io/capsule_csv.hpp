#pragma once
// capsule.csv: the thesis's capsule log (Fig 3.13), 11 + 2N columns for N cameras (13 when N = 1):
//   timer_hi,timer_lo,optic_0_dy,optic_0_dx,...,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z
// accel m/s^2, gyro rad/s, mag uT, printed with enough decimals that raw int16 codes round-trip exactly
// (given the ImuScale). capsule_ext.csv holds what the thesis layout lacks: t_s, delivered, squal.
// Layout details and the number format: docs/files.md.
#include "golden/common/records/samples.hpp"
#include "golden/common/io/read_options.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wf::golden::io {

/// Decimal places used for a quantity whose LSB is lsb (in the unit written): max(5, ceil(log10(10 / lsb))),
/// so the printed value is within lsb / 20 of code * lsb and the code is recovered exactly.
int capsule_decimals(double lsb);

/// Writes every sample (delivered or not) in the thesis capsule layout. Returns the SHA-256 hex.
std::string write_capsule_csv(const std::filesystem::path& file, const std::vector<CapsuleSample>& capsule,
                              const ImuScale& scale);

/// Reads the thesis capsule layout. Raw codes = round(SI / options.imu_scale); t_s from the timer bytes
/// (unwrapped at each decrease) / options.capsule_timer_hz; delivered = true; squal = options.assumed_squal.
std::vector<CapsuleSample> read_capsule_csv(const std::filesystem::path& file, const ReadOptions& options = {});

/// Writes capsule_ext.csv (t_s,delivered,optic_0_squal,...), one row per capsule.csv row. Returns SHA-256 hex.
std::string write_capsule_ext_csv(const std::filesystem::path& file, const std::vector<CapsuleSample>& capsule);

/// Reads capsule_ext.csv into samples read from capsule.csv (same row count and camera count).
void read_capsule_ext_csv(const std::filesystem::path& file, std::vector<CapsuleSample>& capsule,
                          const ReadOptions& options = {});

}  // namespace wf::golden::io
