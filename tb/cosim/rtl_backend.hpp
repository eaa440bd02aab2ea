#pragma once
// The verilated wf_top behind RtlChip, as an interface with one implementation per build of the RTL:
// the fast build (verilated without tracing, used for every co-simulation) and the traced build
// (verilated with FST tracing, used only to re-run the samples around a mismatch). Verilator compiles
// tracing into the evaluation code itself, so a model that can trace pays for it on every cycle even
// while no trace is open; hence two builds (docs/rtl.md, "Co-simulation speed").
#include "model/record/chip_record.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace wf::tb {

/// One verilated build of wf_top, driven sample by sample (see RtlChip for the meaning of each call).
class RtlBackend {
 public:
  virtual ~RtlBackend() = default;
  /// Asynchronous reset pulse.
  virtual void reset() = 0;
  /// Register write; true when the RTL flagged the address as invalid.
  virtual bool write_reg(int addr, std::int64_t raw) = 0;
  /// Register read (raw, sign-extended to 32 bits).
  virtual std::int64_t read_reg(int addr) = 0;
  /// One sample through the input stream, the datapath and the output stream.
  virtual model::ChipOutput step(const model::ChipInput& in) = 0;
  /// Clock cycles since construction.
  virtual std::uint64_t cycles() const = 0;
  /// Cycles from input acceptance to output valid, last sample.
  virtual std::uint64_t last_sample_cycles() const = 0;
  /// Opens an FST file, dumping paused; throws std::logic_error in the fast build.
  virtual void trace_open(const std::string& path) = 0;
  /// Starts or pauses dumping.
  virtual void set_trace_active(bool on) = 0;
  /// Flushes and closes the trace (no-op when none is open).
  virtual void trace_close() = 0;
};

/// The fast build: no tracing compiled in (tb/cosim/rtl_backend_fast.cpp).
std::unique_ptr<RtlBackend> make_fast_backend();
/// The traced build: FST tracing compiled in (tb/cosim/rtl_backend_traced.cpp).
std::unique_ptr<RtlBackend> make_traced_backend();

}  // namespace wf::tb
