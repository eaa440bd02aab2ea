#pragma once
// The verilated chip (RtlChip, fast build) as the host's chip (host/chip_driver/chip.hpp), and the
// `--arith rtl` localizers: the chip driver's host steps unchanged, every sample through the RTL.
#include "host/chip_driver/chip.hpp"
#include "tb/cosim/rtl_chip.hpp"

namespace wf::tb {

/// RtlChip behind host::Chip: register writes go over the 32-bit register bus, the state reset is a
/// CTRL write. The RTL clamps and flags a write outside the register's range as the model does.
class RtlHostChip final : public host::Chip {
 public:
  bool write_reg(model::Reg r, std::int64_t raw) override;
  void reset_state() override;
  std::array<std::int64_t, model::kRegCount> regs() override;
  model::ChipOutput step(const model::ChipInput& in) override { return chip_.step(in); }

 private:
  RtlChip chip_;
};

/// Makes an RtlHostChip per run (the chip driver's ChipMaker for `--arith rtl`).
host::ChipMaker rtl_chip_maker();

/// Registers odometry-imu, odometry-mag and magnetofuse with --arith rtl in the localize registry.
void register_rtl_localizers();

}  // namespace wf::tb
