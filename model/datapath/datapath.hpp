#pragma once
// The whole capsule datapath (the chip): register file, calibration -> AHRS -> heading, flow
// accumulation, fusion; one ChipInput in, one ChipOutput out per sample (docs/architecture.md, "Data flow 2").
#include "model/datapath/ahrs.hpp"
#include "model/datapath/calib.hpp"
#include "model/datapath/flow_accum.hpp"
#include "model/datapath/fusion.hpp"
#include "model/datapath/heading.hpp"
#include "model/datapath/registers.hpp"
#include "model/record/chip_record.hpp"

#include <cstdint>

namespace wf::model {

/// The bit-accurate chip model. Register writes take effect from the next sample.
class Datapath {
 public:
  /// Chip reset: registers at their reset values, state reset, status clear.
  Datapath();
  /// Writes a register (raw); an out-of-range value is clamped, sets sticky RegClamp and returns true.
  bool write_reg(Reg r, std::int64_t raw);
  /// Loads a whole register file (e.g. from a trace header), clamping as write_reg.
  void load_regs(const std::array<std::int64_t, kRegCount>& raw);
  /// The register file.
  const RegisterFile& regs() const { return regs_; }
  /// Resets the block states (attitude, position, distance) keeping registers and status.
  void reset_state();
  /// Clears the sticky status bits (the RTL's status-clear register write).
  void clear_status() { status_ = 0; }
  /// One sample.
  ChipOutput step(const ChipInput& in);

 private:
  void derive();  // settings structs from the register file, once per write (x-io SetSettings)
  RegisterFile regs_;
  FlowSettings flow_s_;
  CalibSettings calib_s_;
  AhrsSettings ahrs_s_;
  FusionSettings fusion_s_;
  std::int64_t heading_axis_ = 0;
  FlowAccum flow_;
  AhrsBlock ahrs_;
  FusionBlock fusion_;
  std::uint32_t status_ = 0;
};

}  // namespace wf::model
