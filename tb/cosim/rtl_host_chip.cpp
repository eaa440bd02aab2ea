// RtlHostChip and the `--arith rtl` localizers.
#include "tb/cosim/rtl_host_chip.hpp"

#include "golden/algorithms/localize/registry.hpp"
#include "host/chip_driver/chip_driver.hpp"
#include "model/formats/cast.hpp"
#include "tb/cosim/stimulus.hpp"

namespace wf::tb {

bool RtlHostChip::write_reg(model::Reg r, std::int64_t raw) {
  const int addr = static_cast<int>(r);
  chip_.write_reg(addr, raw);
  return chip_.read_reg(addr) != raw;
}

void RtlHostChip::reset_state() { chip_.write_reg(kCtrlAddr, 0); }

std::array<std::int64_t, model::kRegCount> RtlHostChip::regs() {
  std::array<std::int64_t, model::kRegCount> raw{};
  for (int k = 0; k < model::kRegCount; ++k) raw[static_cast<std::size_t>(k)] = chip_.read_reg(k);
  return raw;
}

host::ChipMaker rtl_chip_maker() {
  return [] { return std::make_unique<RtlHostChip>(); };
}

void register_rtl_localizers() {
  for (const host::ChipMethod m :
       {host::ChipMethod::kOdometryImu, host::ChipMethod::kOdometryMag, host::ChipMethod::kMagnetOFuse}) {
    golden::register_localizer(
        host::method_name(m), "rtl",
        [m](const golden::RunData& run, const golden::Config& config, const golden::LocalizeOptions& options) {
          host::FixedRun r = host::run_fixed(run, config, m, rtl_chip_maker());
          host::note_magnetic_rejection(r, m, config, options);
          return std::move(r.track);
        },
        "verilated RTL (rtl/wf_top.sv) of " + host::method_name(m) + ", through the same chip driver as --arith fixed");
  }
}

}  // namespace wf::tb
