// RecordPipe and PipeChip (tb/cosim/record_pipe.hpp).
#include "tb/cosim/record_pipe.hpp"

#include <memory>
#include <utility>

namespace wf::tb {

void RecordPipe::set_regs(const Regs& regs) {
  {
    const std::lock_guard<std::mutex> lock(mu_);
    regs_ = regs;
  }
  cv_.notify_all();
}

void RecordPipe::push(const model::ChipRecord& rec) {
  fill_.push_back(rec);
  if (fill_.size() < kChunkRecords) return;
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [this] { return cancelled_ || queue_.size() < kMaxChunks; });
  if (cancelled_) throw PipeCancelled();
  flush_locked();
  lock.unlock();
  cv_.notify_all();
}

void RecordPipe::flush_locked() {
  if (fill_.empty()) return;
  queue_.push_back(std::move(fill_));
  fill_ = {};
  fill_.reserve(kChunkRecords);
}

void RecordPipe::finish() {
  {
    const std::lock_guard<std::mutex> lock(mu_);
    if (!cancelled_) flush_locked();
    finished_ = true;
  }
  cv_.notify_all();
}

std::optional<RecordPipe::Regs> RecordPipe::regs() {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [this] { return regs_.has_value() || finished_; });
  return regs_;
}

bool RecordPipe::pop(model::ChipRecord& rec) {
  if (drain_at_ == drain_.size()) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [this] { return !queue_.empty() || finished_; });
    if (queue_.empty()) return false;
    drain_ = std::move(queue_.front());
    queue_.pop_front();
    drain_at_ = 0;
    lock.unlock();
    cv_.notify_all();
  }
  rec = drain_[drain_at_++];
  return true;
}

void RecordPipe::cancel() {
  {
    const std::lock_guard<std::mutex> lock(mu_);
    cancelled_ = true;
    queue_.clear();
  }
  cv_.notify_all();
}

model::ChipOutput PipeChip::step(const model::ChipInput& in) {
  if (!started_) {
    pipe_.set_regs(chip_.regs());
    started_ = true;
  }
  model::ChipRecord rec;
  rec.in = in;
  rec.out = chip_.step(in);
  pipe_.push(rec);
  return rec.out;
}

host::ChipMaker pipe_chip_maker(RecordPipe& pipe) {
  return [&pipe] { return std::make_unique<PipeChip>(pipe); };
}

}  // namespace wf::tb
