#pragma once
// RtlChip: the verilated wf_top driven by chip I/O records (model/record/chip_record.hpp). One call to
// step() is one sample: the input record goes in through the valid/ready input stream, the output
// record comes back through the output stream; the cycles in between are counted. The fast build
// (default) has no tracing compiled in; the traced build can switch an FST trace on and off at sample
// granularity (the lock-step harness re-runs the samples around a mismatch on it).
#include "model/formats/formats.hpp"
#include "model/record/chip_record.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace wf::tb {

class RtlBackend;

/// The verilated chip, sample by sample.
class RtlChip {
 public:
  /// Which verilated build of wf_top runs.
  enum class Build {
    kFast,    ///< no tracing compiled in (every co-simulation)
    kTraced,  ///< FST tracing compiled in (waveforms; slower on every cycle)
  };
  /// Builds the model and applies reset (all registers at their reset values).
  explicit RtlChip(Build build = Build::kFast);
  ~RtlChip();
  RtlChip(const RtlChip&) = delete;
  RtlChip& operator=(const RtlChip&) = delete;

  /// Asynchronous reset pulse: registers back to reset values, status cleared, state cleared.
  void reset();
  /// Register write through the register interface (raw value, bus is 32-bit signed). Returns true
  /// when the RTL flagged the address as invalid (reg_err_o).
  bool write_reg(int addr, std::int64_t raw);
  /// Register read (raw, sign-extended per the register's format).
  std::int64_t read_reg(int addr);
  /// Clears the sticky status bits (write to the status register).
  void clear_status();
  /// Runs one sample through the chip: input stream handshake, datapath, output stream handshake.
  model::ChipOutput step(const model::ChipInput& in);

  /// Clock cycles since construction.
  std::uint64_t cycles() const;
  /// Cycles from input acceptance to output valid, for the last sample.
  std::uint64_t last_sample_cycles() const;

  /// Opens an FST file; dumping starts paused (see set_trace_active). Traced build only (throws
  /// std::logic_error in the fast build).
  void trace_open(const std::string& path);
  /// Starts or pauses dumping cycles to the open trace.
  void set_trace_active(bool on);
  /// Flushes and closes the trace.
  void trace_close();

 private:
  std::unique_ptr<RtlBackend> backend_;
};

/// Sign-extends the low `width` bits of `bits` (verilated ports carry signed values as unsigned words).
constexpr std::int64_t sign_extend(std::uint64_t bits, int width, bool is_signed) {
  if (width >= 64) return static_cast<std::int64_t>(bits);
  const std::uint64_t mask = (std::uint64_t{1} << width) - 1;
  bits &= mask;
  if (!is_signed) return static_cast<std::int64_t>(bits);
  const std::uint64_t sign = std::uint64_t{1} << (width - 1);
  return static_cast<std::int64_t>(bits ^ sign) - static_cast<std::int64_t>(sign);
}

/// Low `width` bits of a raw value, as a verilated port expects them.
constexpr std::uint64_t to_port(std::int64_t raw, int width) {
  const auto u = static_cast<std::uint64_t>(raw);
  return width >= 64 ? u : u & ((std::uint64_t{1} << width) - 1);
}

}  // namespace wf::tb
