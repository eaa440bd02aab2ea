#pragma once
// Cycle-by-cycle pin states of the pin-level chip rtl/wf_chip.sv (docs/chip-pins.md) for a vector script:
// reset, register writes (and read-backs), samples (the input record written over SPI, the output record
// read back), pin resets. Each cycle carries the expected MISO/irq values and a compare mask. The cycles
// go to a CycleSink as runs of identical cycles and as whole SPI bits, so a writer handles them in bulk.
#include "model/formats/chip_pins.hpp"
#include "model/record/trace_io.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wf::host {

/// Tester settings of a vector set (one vector = one clk_i cycle).
struct VectorSettings {
  int clk_per_sck_half = model::kClkPerSckHalf;  ///< clk cycles per SCK phase (at least that)
  int cs_gap_cycles = 2 * model::kClkPerSckHalf;         ///< clk cycles CS stays high between transactions
  int reset_cycles = 4;           ///< clk cycles rst_ni is held low at the start (and at a pin reset)
  int sample_wait_cycles = 400;   ///< clk cycles from WriteIn to ReadOut (the worst sample takes 225, docs/rtl.md)
  double period_ns = 100.0;       ///< tester period of one vector [ns]
  std::size_t max_samples = 0;    ///< records to use from the trace; 0 = all
  bool read_back_regs = true;     ///< read every register back after programming it
  bool program_only = false;      ///< no samples: reset and register programming only
};

/// One driven pin of wf_chip, in the bit order of a vector's input word.
enum class InPin : int { kRstN = 0, kSck = 1, kCsN = 2, kMosi = 3 };
/// One compared pin of wf_chip, in the bit order of a vector's expect/mask words.
enum class OutPin : int { kMiso = 0, kIrq = 1 };

/// Pin names of the input word (bit k = kInPinNames[k]) and of the output word, as in rtl/wf_chip.sv.
inline constexpr const char* kInPinNames[] = {"rst_ni", "spi_sck_i", "spi_csn_i", "spi_mosi_i"};
/// Output pin names, bit order of the expect and mask words.
inline constexpr const char* kOutPinNames[] = {"spi_miso_o", "irq_o"};
/// Number of driven pins (clk_i excluded: the tester pulses it once per vector).
inline constexpr int kInPins = 4;
/// Number of compared pins.
inline constexpr int kOutPins = 2;

/// Pin states of one clk cycle.
struct PinCycle {
  std::uint8_t in = 0;      ///< driven pins, bit InPin
  std::uint8_t expect = 0;  ///< expected outputs after the cycle's rising clock edge, bit OutPin
  std::uint8_t mask = 0;    ///< 1 = compare that output in this cycle
  bool operator==(const PinCycle&) const = default;
};

/// n identical cycles.
struct PinRun {
  PinCycle cycle;     ///< the pin states
  std::size_t n = 0;  ///< how many cycles
};

/// One SPI bit inside a transaction (CS low, reset released): MOSI driven, MISO and irq expected or not.
struct SpiBit {
  bool mosi = false;          ///< MOSI level for the whole bit
  std::optional<bool> miso;   ///< MISO expected at the strobe (nullopt = not compared)
  std::optional<bool> irq;    ///< irq expected at the strobe (nullopt = not compared)
};

/// The runs of one SPI bit: SCK low with MOSI set, the strobe cycle (last of the low phase), SCK high.
/// The one definition of a bit's cycles, used by the generator and by the STIL macros.
std::array<PinRun, 3> spi_bit_runs(const SpiBit& b, const VectorSettings& s);

/// Receives the cycles of a vector set in order.
class CycleSink {
 public:
  virtual ~CycleSink() = default;
  /// n identical cycles.
  virtual void cycles(const PinCycle& c, std::size_t n) = 0;
  /// One SPI bit; by default its spi_bit_runs.
  virtual void spi_bit(const SpiBit& b, const VectorSettings& s) {
    for (const PinRun& r : spi_bit_runs(b, s)) cycles(r.cycle, r.n);
  }
};

/// One step of a vector script, in the order the SPI master performs it.
struct VectorStep {
  /// What the step does at the pins.
  enum class Kind { kWriteReg, kReadReg, kSample, kPinReset };
  Kind kind = Kind::kSample;  ///< the step
  int addr = 0;               ///< WriteReg / ReadReg: register address (docs/chip-pins.md, "Addresses")
  std::int64_t raw = 0;       ///< WriteReg: value written; ReadReg: value expected back
  bool refused = false;       ///< WriteReg / ReadReg: unmapped address, the chip refuses it (ProtoErr next)
  model::ChipRecord record;   ///< Sample: inputs written, outputs expected
};

/// Counts of a generated vector set (for the manifest).
struct VectorCounts {
  std::size_t cycles = 0;          ///< clk cycles = vectors
  std::size_t samples = 0;         ///< Sample steps
  std::size_t transactions = 0;    ///< SPI transactions
  std::size_t program_cycles = 0;  ///< cycles before the first sample (reset, registers)
  std::size_t compare_cycles = 0;  ///< cycles with at least one compared output
};

/// The script of a trace: write every register of the header, read each back (if set), then the first
/// s.max_samples records (all if 0).
std::vector<VectorStep> trace_script(const model::Trace& trace, const VectorSettings& s);

/// Drives the script through the master's side of the SPI protocol into `sink`, starting with a reset.
/// Throws std::invalid_argument on settings the chip cannot follow.
VectorCounts generate_vectors(const std::vector<VectorStep>& script, const VectorSettings& s, CycleSink& sink);

/// A vector set held in memory (tests and small sets).
struct VectorSet {
  std::vector<PinCycle> cycles;  ///< one per clk cycle
  VectorCounts counts;           ///< its counts
};

/// The vectors of a trace in memory (trace_script, generate_vectors).
VectorSet build_vectors(const model::Trace& trace, const VectorSettings& s);

}  // namespace wf::host
