#pragma once
// Stimuli for the lock-step co-simulation: constrained-random record streams with register
// writes mid-stream, directed corner cases, and the model as the reference side.
#include "model/datapath/datapath.hpp"
#include "model/record/chip_record.hpp"
#include "model/record/trace_io.hpp"
#include "tb/cosim/lockstep.hpp"
#include "tb/cosim/record_pipe.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace wf::tb {

/// Inputs plus the register writes that go with them.
struct Stimulus {
  std::vector<model::ChipInput> inputs;  ///< one per sample
  std::vector<RegWrite> writes;          ///< applied before their sample (sorted)
};

/// Register address of the status register: a write clears the sticky bits.
inline constexpr int kStatusAddr = model::kRegCount;
/// Register address of the control register: a write resets the block states.
inline constexpr int kCtrlAddr = model::kRegCount + 1;

/// Constrained-random stream: IMU codes around a slowly turning capsule (occasionally full scale or
/// zero), camera counts over the whole int8 range with random contact, host fixes on some samples
/// (some with a zero moment), register writes every few hundred samples (some out of range, status
/// clears and state resets).
Stimulus random_stimulus(std::uint64_t seed, std::size_t samples);

/// Directed corner cases: full-scale counts every sample, zero accelerometer / magnetometer, full-scale
/// and over-range gyroscope, zero host moment, saturating position and distance accumulators,
/// register writes mid-stream (out of range, status clear, state reset).
Stimulus corner_stimulus();

/// The register writes that load a trace's register values (before sample 0).
std::vector<RegWrite> trace_writes(const model::Trace& trace);
/// The register writes that load these register values (registers.def order), as trace_writes(trace).
std::vector<RegWrite> trace_writes(const std::array<std::int64_t, model::kRegCount>& regs);

/// The fixed model as the reference side of the lock-step; `dp` must outlive the returned object.
Reference model_reference(model::Datapath& dp);
/// Expected outputs read back in sample order, sample k's from `out_at(k)`: a recorded trace's outputs.
Reference recorded_reference(std::function<model::ChipOutput(std::size_t)> out_at);

}  // namespace wf::tb

namespace wf::tb {

/// Where the expected outputs of a trace co-simulation come from.
enum class TraceReference {
  kModel,  ///< re-run the fixed model in lock-step (same register writes)
  kTrace,  ///< the outputs recorded in the trace (e.g. a checked-in golden trace)
};

/// Co-simulates a trace (registers + records): the trace's registers are written, the block states
/// reset and the status cleared before sample 0, then every record's inputs go through the RTL.
LockstepReport cosim_trace(const model::Trace& trace, TraceReference reference, const LockstepOptions& options);

/// cosim_trace on a trace that another thread is making into `pipe` (tb/cosim/record_pipe.hpp): the
/// same writes, records and comparison, each record co-simulated as it arrives. Cancels the pipe when
/// it returns (at the end or at the first mismatch). No registers (the producer made no sample): an
/// empty report.
LockstepReport cosim_stream(RecordPipe& pipe, TraceReference reference, const LockstepOptions& options);

}  // namespace wf::tb
