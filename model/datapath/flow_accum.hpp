#pragma once
// Optical-flow accumulation (odometry, eq 3.5): per-camera int8 counts and surface quality in,
// the displacement D_mx of this sample and the total distance travelled out.
#include "model/datapath/registers.hpp"
#include "model/record/chip_record.hpp"

#include <array>
#include <cstdint>

namespace wf::model {

/// Raw register values used by FlowAccum.
struct FlowSettings {
  std::int64_t squal_min = 1;   ///< Select: contact when squal >= squal_min
  std::int64_t cam_mask = 15;   ///< Select: bit c enables camera c
  std::int64_t dx_coef = 0;     ///< DxCoef: m per count
  /// Reads the settings from the register file.
  static FlowSettings from(const RegisterFile& r);
};

/// Output of one FlowAccum step.
struct FlowOut {
  std::int64_t d_mx = 0;  ///< Dmx: mean in-contact dx times dx_coef, m
  std::int64_t dist = 0;  ///< Dist: running sum of |D_mx|, m
  int n_contact = 0;      ///< cameras in wall contact this sample
};

/// 1/n in Recip for n = 0..4 cameras (entry 0 unused): round(2^30 / n).
inline constexpr std::array<std::int64_t, kCameras + 1> kRecip = {0, 1 << 30, 1 << 29, 357913941, 1 << 28};

/// The flow accumulation block: mean of the in-contact cameras' dx, scaled to metres, and the distance sum.
class FlowAccum {
 public:
  /// Clears the total distance.
  void reset() { dist_ = 0; }
  /// One sample. Clips set sticky SatFlow in `status`.
  FlowOut step(const std::array<CameraIn, kCameras>& cams, const FlowSettings& s, std::uint32_t& status);

 private:
  std::int64_t dist_ = 0;  ///< Dist raw
};

}  // namespace wf::model
