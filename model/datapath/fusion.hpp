#pragma once
// Complementary fusion (MagnetOFuse, docs/fusion.md): D = D_mx * dir, and with a valid host fix
// P = alpha * P_mag + (1 - alpha) * (P_prev + D), alpha = min(alpha_min + slope * |D_mx|, alpha_max),
// evaluated as P = pred + alpha * (P_mag - pred), pred = P_prev + D (one product per axis).
// Without a fix it is pure odometry, P = P_prev + D (eq 3.6 / 5.12). FuseEnable 1 and 2 take the first valid
// fix as the position (alpha reported as 1); mode 1 then fuses every valid fix, mode 2 never again.
// The reported alpha is 0 on samples where nothing is fused (as the float MagnetOFuse reports).
#include "model/datapath/registers.hpp"
#include "model/record/chip_record.hpp"

#include <array>
#include <cstdint>

namespace wf::model {

/// Raw register values used by the fusion block.
struct FusionSettings {
  std::int64_t dir_source = 0;   ///< Select: 0 AHRS heading, 1 host moment direction
  std::int64_t fuse_mode = 0;    ///< Select: 0 odometry, 1 fuse valid fixes, 2 start at the first fix
  std::int64_t alpha_min = 0;    ///< Alpha
  std::int64_t alpha_max = 0;    ///< Alpha
  std::int64_t alpha_slope = 0;  ///< AlphaSlope, 1/m
  std::array<std::int64_t, 3> start{};  ///< FixPos: P_0, m
  /// Reads the settings from the register file.
  static FusionSettings from(const RegisterFile& r);
};

/// Output of one fusion step.
struct FusionOut {
  std::array<std::int64_t, 3> pos{};  ///< Pos, m
  std::int64_t alpha = 0;             ///< Alpha used this sample (1 at the first fix, 0 when none fused)
  bool fix_used = false;              ///< a host fix was fused (or taken as the first position)
  bool have_direction = false;        ///< a host moment direction is latched
};

/// The fusion block. State: position, latched moment direction, whether a first fix was taken.
class FusionBlock {
 public:
  /// Position to P_0, no direction latched, no fix seen.
  void reset(const FusionSettings& s);
  /// One sample: d_mx (Dmx raw), AHRS heading (Heading raw), the host fix fields of the input record.
  /// Clips set sticky SatFusion; a zero host moment sets ZeroNorm and keeps the last direction.
  FusionOut step(std::int64_t d_mx, const std::array<std::int64_t, 3>& heading, const ChipInput& in,
                 const FusionSettings& s, std::uint32_t& status);

 private:
  std::array<std::int64_t, 3> pos_{};  ///< Pos raw
  std::array<std::int64_t, 3> dir_{};  ///< Unit raw: latched host moment direction
  bool have_dir_ = false;
  bool have_fix_ = false;
};

}  // namespace wf::model
