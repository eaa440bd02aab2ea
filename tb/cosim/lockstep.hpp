#pragma once
// Lock-step co-simulation: the RTL and a reference (the fixed model, or a trace of its
// outputs) see the same inputs and register writes; every output field of every sample must be equal.
// The run stops at the first mismatch, reports sample, field, expected and actual (hex and real), and
// re-runs the stream with an FST trace of the samples around it.
#include "model/formats/formats.hpp"
#include "model/record/chip_record.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace wf::tb {

/// A register write applied before a given sample (mid-stream writes are part of the stimulus).
struct RegWrite {
  std::size_t before_sample = 0;  ///< applied just before this sample index
  int addr = 0;                   ///< register address (model::Reg order; kRegCount = status)
  std::int64_t raw = 0;           ///< raw value on the 32-bit bus
};

/// The reference side of the lock-step: same stimulus, expected outputs.
struct Reference {
  std::function<void()> reset;                                      ///< back to reset state
  std::function<void(int addr, std::int64_t raw)> write;            ///< register write
  std::function<model::ChipOutput(const model::ChipInput&)> step;  ///< one sample
};

/// Options of one co-simulation run.
struct LockstepOptions {
  std::string fst_path = "cosim_mismatch.fst";  ///< waveform written on a mismatch ("" = none)
  std::size_t window_before = 3;                ///< samples traced before the mismatching one
};

/// The first mismatch: where, which field, and both values.
struct Mismatch {
  std::size_t sample = 0;      ///< sample index in the stream
  std::string field;           ///< fields.def name
  std::int64_t expected = 0;   ///< model raw value
  std::int64_t actual = 0;     ///< RTL raw value
  double expected_real = 0.0;  ///< model value in real units
  double actual_real = 0.0;    ///< RTL value in real units
  std::string fst_path;        ///< waveform of the samples around it ("" if none was written)
  /// One human-readable line: sample, field, hex and real values, waveform path.
  std::string describe() const;
};

/// What a run measured.
struct LockstepReport {
  std::size_t samples = 0;               ///< samples compared
  std::size_t mismatches = 0;            ///< 0 or 1 (the run stops at the first)
  std::optional<Mismatch> first;         ///< the first mismatch
  std::uint64_t cycles = 0;              ///< clock cycles spent in samples
  std::uint64_t max_sample_cycles = 0;   ///< longest sample, cycles
  double seconds = 0.0;                  ///< wall time of the compared run
  /// Mean cycles per sample.
  double cycles_per_sample() const { return samples ? static_cast<double>(cycles) / samples : 0.0; }
  /// Simulation speed, samples per second of wall time.
  double samples_per_second() const { return seconds > 0 ? samples / seconds : 0.0; }
};

/// Runs inputs (plus register writes, sorted by before_sample) through the RTL and the reference.
LockstepReport run_lockstep(const std::vector<model::ChipInput>& inputs, const std::vector<RegWrite>& writes,
                            const Reference& reference, const LockstepOptions& options = {});

/// Sample k's input, asked for k = 0, 1, 2, ... (and once more past a mismatch); nullptr past the last
/// sample. The pointer is read before the next call.
using InputSource = std::function<const model::ChipInput*(std::size_t k)>;

/// run_lockstep over inputs that arrive as the run goes (e.g. from the thread that makes the trace):
/// `history` holds every input `next` has returned, in order (the waveform re-run reads it).
LockstepReport run_lockstep_from(const InputSource& next, const std::vector<model::ChipInput>& history,
                                 const std::vector<RegWrite>& writes, const Reference& reference,
                                 const LockstepOptions& options = {});

/// Compares one output record; returns the first differing field (fields.def order) if any.
std::optional<Mismatch> compare_outputs(std::size_t sample, const model::ChipOutput& expected,
                                        const model::ChipOutput& actual);

}  // namespace wf::tb
