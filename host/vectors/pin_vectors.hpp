#pragma once
// Cycle-by-cycle pin states of the pin-level chip rtl/wf_chip.sv (docs/chip-pins.md) for a chip trace:
// reset, the register programming (and read-back), then per sample the input record written over SPI
// and the output record read back, with the expected MISO/irq values and a compare mask per cycle.
#include "model/formats/chip_pins.hpp"
#include "model/record/trace_io.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace wf::host {

/// Tester settings of a vector set (one vector = one clk_i cycle).
struct VectorSettings {
  int clk_per_sck_half = model::kClkPerSckHalf;  ///< clk cycles per SCK phase (at least that)
  int cs_gap_cycles = 2 * model::kClkPerSckHalf;         ///< clk cycles CS stays high between transactions
  int reset_cycles = 4;           ///< clk cycles rst_ni is held low at the start
  int sample_wait_cycles = 400;   ///< clk cycles from WriteIn to ReadOut (the worst sample takes 225, docs/rtl.md)
  double period_ns = 100.0;       ///< tester period of one vector [ns]
  std::size_t max_samples = 0;    ///< records to use from the trace; 0 = all
  bool read_back_regs = true;     ///< read every register back after programming it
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
};

/// A vector set with its phase counts (for the manifest).
struct VectorSet {
  std::vector<PinCycle> cycles;  ///< one per clk cycle
  std::size_t samples = 0;       ///< trace records used
  std::size_t transactions = 0;  ///< SPI transactions
  std::size_t program_cycles = 0;  ///< cycles of reset and register programming before the first sample
};

/// Builds the vectors of a trace; throws std::invalid_argument on settings the chip cannot follow.
VectorSet build_vectors(const model::Trace& trace, const VectorSettings& s);

}  // namespace wf::host
