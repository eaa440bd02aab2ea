#pragma once
// The chip the host drives, behind one interface, so that every host step (registers from the
// configuration, inputs from run data, tracks from outputs) exists once whichever chip runs: the
// fixed-point model (ModelChip, `--arith fixed`) or the verilated RTL (tb/cosim/rtl_host_chip.hpp,
// `--arith rtl`).
#include "model/datapath/datapath.hpp"
#include "model/record/chip_record.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>

namespace wf::host {

/// A chip in its reset state, driven through its register interface and its sample stream.
class Chip {
 public:
  virtual ~Chip() = default;
  /// Writes a raw register value; the chip clamps it to the register's legal range (which sets sticky
  /// RegClamp); true if it was clamped.
  virtual bool write_reg(model::Reg r, std::int64_t raw) = 0;
  /// Writes a register from a value in real units: converted by the host to the register's format
  /// (the bus carries raw words), then written; true if the conversion clipped or the chip clamped.
  bool write_reg_real(model::Reg r, double value) {
    bool clipped = false;
    const std::int64_t raw = model::RegisterFile::raw_of(r, value, clipped);
    return write_reg(r, raw) || clipped;
  }
  /// Resets the block states (attitude, distance, position from Start, no direction, no fix).
  virtual void reset_state() = 0;
  /// Raw values every register holds (registers.def order).
  virtual std::array<std::int64_t, model::kRegCount> regs() = 0;
  /// One sample through the chip.
  virtual model::ChipOutput step(const model::ChipInput& in) = 0;
};

/// The fixed-point model as the chip; a view of a Datapath owned by the caller.
class ModelChip final : public Chip {
 public:
  /// Drives `dp`, which must outlive this object.
  explicit ModelChip(model::Datapath& dp) : dp_(dp) {}
  bool write_reg(model::Reg r, std::int64_t raw) override { return dp_.write_reg(r, raw); }
  void reset_state() override { dp_.reset_state(); }
  std::array<std::int64_t, model::kRegCount> regs() override {
    std::array<std::int64_t, model::kRegCount> raw{};
    for (int k = 0; k < model::kRegCount; ++k) raw[static_cast<std::size_t>(k)] = dp_.regs().get(static_cast<model::Reg>(k));
    return raw;
  }
  model::ChipOutput step(const model::ChipInput& in) override { return dp_.step(in); }

 private:
  model::Datapath& dp_;
};

/// Makes a fresh chip in its reset state (one per run); empty = the fixed-point model.
using ChipMaker = std::function<std::unique_ptr<Chip>()>;

}  // namespace wf::host
