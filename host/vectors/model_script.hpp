#pragma once
// Vector scripts whose expected outputs come from the bit-accurate model (model::Datapath) rather than
// from a recorded trace: an input stream with register writes and pin resets anywhere in it, and the
// corner set (docs/chip-pins.md, "Vector sets") built on it.
#include "host/vectors/pin_vectors.hpp"
#include "model/record/chip_record.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wf::host {

/// A register write at a point of the stream. Addresses as on the SPI bus: 0 .. kRegCount-1 the settings,
/// kRegCount the status (a write clears it), kRegCount+1 CTRL (a write resets the block states), anything
/// above is unmapped (the chip refuses it).
struct StreamWrite {
  std::size_t before_sample = 0;  ///< performed just before this sample index
  int addr = 0;                   ///< register address
  std::int64_t raw = 0;           ///< 32-bit raw value written
};

/// An input stream for the model: samples, register writes, and pin resets before given samples.
struct ModelStream {
  std::vector<model::ChipInput> inputs;   ///< one per sample
  std::vector<StreamWrite> writes;        ///< in order of before_sample
  std::vector<std::size_t> pin_resets;    ///< rst_ni pulsed before these sample indices (sorted)
};

/// What a model script exercised beyond the status bits.
struct ScriptReach {
  int regs_clamped = 0;     ///< settings registers a write of the script clamped
  int regs_clampable = 0;   ///< settings registers whose legal range is narrower than 32 bits
  int refused = 0;          ///< transactions to unmapped addresses
  int pin_resets = 0;       ///< pin resets after the first
};

/// The script of a stream: every settings write is followed by a read-back of the value the model holds
/// (the clamped value), writes to unmapped addresses are marked refused, a pin reset returns the model to
/// its reset state, and each sample's expected outputs are the model's. `reach` (optional) gets counts.
std::vector<VectorStep> model_script(const ModelStream& stream, ScriptReach* reach = nullptr);

/// The corner set around `base` (e.g. the co-simulation's directed corners): first every settings
/// register written at INT32_MAX and INT32_MIN (each read back: the clamped registers clamp) and then
/// back to its reset value, a write and a read at an unmapped address, then `base` with a pin reset half
/// way (the registers `base` wrote before it are written again after it), a rejection segment (both AHRS
/// sensors rejected until their recovery trigger fires), and the register-extremes segments.
ModelStream corner_stream(const ModelStream& base);

}  // namespace wf::host
