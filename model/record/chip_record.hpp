#pragma once
// The chip I/O record (docs/model.md): one sample's chip inputs and outputs as raw fixed-point integers.
// Golden traces, co-simulation and test vectors all carry it. Field order and formats:
// model/formats/fields.def. Bit-exactness between model and RTL is defined on this record.
#include "model/formats/formats.hpp"

#include <array>
#include <cstdint>

namespace wf::model {

/// Side-wall cameras at the chip boundary (absent cameras report squal 0).
inline constexpr int kCameras = 4;

/// One camera report at the chip boundary.
struct CameraIn {
  std::int64_t dx = 0;     ///< CamCount: counts along the capsule axis
  std::int64_t dy = 0;     ///< CamCount: counts across (carried, not used by the datapath)
  std::int64_t squal = 0;  ///< Squal: surface quality, 0 = no wall contact
};

/// The chip's inputs for one sample (raw values in the formats of fields.def).
struct ChipInput {
  std::array<std::int64_t, 3> accel{};       ///< ImuRaw accelerometer
  std::array<std::int64_t, 3> gyro{};        ///< ImuRaw gyroscope
  std::array<std::int64_t, 3> mag{};         ///< ImuRaw magnetometer
  std::array<CameraIn, kCameras> cam{};      ///< camera reports
  std::int64_t fix_valid = 0;                ///< Bit: a host fix arrives with this sample
  std::array<std::int64_t, 3> fix_pos{};     ///< FixPos: magnet position, m
  std::array<std::int64_t, 3> fix_moment{};  ///< FixMoment: magnet moment (direction used)
};

/// The chip's outputs for one sample.
struct ChipOutput {
  std::array<std::int64_t, 4> quat{};     ///< Quat: attitude w, x, y, z
  std::array<std::int64_t, 3> heading{};  ///< Heading: R(q) * long axis
  std::int64_t d_mx = 0;                  ///< Dmx: displacement this sample, m
  std::int64_t dist = 0;                  ///< Dist: total distance, m
  std::array<std::int64_t, 3> pos{};      ///< Pos: fused / odometry position, m
  std::int64_t alpha = 0;                 ///< Alpha: fusion coefficient this sample
  std::int64_t status = 0;                ///< Select: sticky status bits (status.def)
  std::int64_t flags = 0;                 ///< Select: live flags (status.def)
  /// Field-wise equality (the bit-exactness contract).
  bool operator==(const ChipOutput&) const = default;
};

/// One sample at the chip boundary.
struct ChipRecord {
  ChipInput in;    ///< what the chip receives
  ChipOutput out;  ///< what the chip produces
};

/// Description of one record field (fields.def).
struct FieldInfo {
  const char* name;          ///< CSV column / SV name
  const FormatInfo* format;  ///< fixed-point format
  bool output;               ///< chip output (true) or input
};

/// All record fields in serialization order.
inline constexpr FieldInfo kFields[] = {
#define WF_FIELD(N, F, D, M) {#N, &fmts::F::info, #D[0] == 'O'},
#include "model/formats/fields.def"
#undef WF_FIELD
};

/// Number of record fields.
inline constexpr int kFieldCount = static_cast<int>(sizeof(kFields) / sizeof(kFields[0]));

/// The record as raw field values in fields.def order.
std::array<std::int64_t, kFieldCount> flatten(const ChipRecord& r);
/// Rebuilds a record from raw field values; throws std::invalid_argument if one does not fit its format.
ChipRecord unflatten(const std::array<std::int64_t, kFieldCount>& v);

}  // namespace wf::model
