#pragma once
// RecordPipe: chip I/O records handed from the thread that makes a trace (the chip driver on the fixed
// model) to the thread that co-simulates it, in order, through a bounded queue of record chunks, so that
// the two run on two cores at once (`wcefuse cosim RUN --threads 2`; docs/rtl.md, "Co-simulation speed").
// One producer, one consumer. PipeChip is the producer's end as the chip driver's chip.
#include "host/chip_driver/chip.hpp"
#include "model/datapath/datapath.hpp"
#include "model/record/chip_record.hpp"

#include <array>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

namespace wf::tb {

/// Thrown by RecordPipe::push once the consumer has cancelled (e.g. it stopped at a mismatch).
class PipeCancelled : public std::runtime_error {
 public:
  PipeCancelled() : std::runtime_error("co-simulation stopped before the trace was made") {}
};

/// Bounded single-producer, single-consumer queue of chip records, plus the register values the records
/// were made with (published before the first record).
class RecordPipe {
 public:
  /// Register values of the chip, registers.def order.
  using Regs = std::array<std::int64_t, model::kRegCount>;

  RecordPipe() = default;
  RecordPipe(const RecordPipe&) = delete;
  RecordPipe& operator=(const RecordPipe&) = delete;

  // Producer side.
  /// Publishes the register values (once, before the first push).
  void set_regs(const Regs& regs);
  /// Appends one record; blocks while the queue is full; throws PipeCancelled after cancel().
  void push(const model::ChipRecord& rec);
  /// No more records (also after an error or PipeCancelled); wakes the consumer.
  void finish();

  // Consumer side.
  /// The register values; blocks until published, nothing when the producer finished without them.
  std::optional<Regs> regs();
  /// The next record; blocks until one is there; false once the producer finished and all were popped.
  bool pop(model::ChipRecord& rec);
  /// Stops the producer at its next push (the consumer wants no more records).
  void cancel();

 private:
  /// Records per chunk: one lock and one wake-up per chunk, not per record.
  static constexpr std::size_t kChunkRecords = 1024;
  /// Chunks queued at most: bounds the memory the producer may run ahead by (about 22 min of a 50 Hz run).
  static constexpr std::size_t kMaxChunks = 64;

  void flush_locked();

  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::vector<model::ChipRecord>> queue_;  // guarded by mu_
  std::optional<Regs> regs_;                          // guarded by mu_
  bool finished_ = false;                             // guarded by mu_
  bool cancelled_ = false;                            // guarded by mu_
  std::vector<model::ChipRecord> fill_;               // producer only
  std::vector<model::ChipRecord> drain_;              // consumer only
  std::size_t drain_at_ = 0;                          // consumer only
};

/// The fixed-point model as the chip driver's chip, passing every record it makes into `pipe` (and its
/// register values before the first). Register writes after the first sample are not passed on (a trace
/// holds only the registers before sample 0; the chip driver writes none later).
class PipeChip final : public host::Chip {
 public:
  /// Feeds `pipe`, which must outlive this object.
  explicit PipeChip(RecordPipe& pipe) : pipe_(pipe) {}
  bool write_reg(model::Reg r, std::int64_t raw) override { return chip_.write_reg(r, raw); }
  void reset_state() override { chip_.reset_state(); }
  std::array<std::int64_t, model::kRegCount> regs() override { return chip_.regs(); }
  model::ChipOutput step(const model::ChipInput& in) override;

 private:
  RecordPipe& pipe_;
  model::Datapath dp_;
  host::ModelChip chip_{dp_};
  bool started_ = false;
};

/// Makes a PipeChip feeding `pipe` (the chip driver's ChipMaker; one chip per run).
host::ChipMaker pipe_chip_maker(RecordPipe& pipe);

}  // namespace wf::tb
