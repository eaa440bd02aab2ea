// RtlChip: forwards to the verilated build it was made with (tb/cosim/rtl_backend.hpp).
#include "tb/cosim/rtl_chip.hpp"

#include "tb/cosim/rtl_backend.hpp"

namespace wf::tb {

namespace {
/// Register address of the status register (write: clears the sticky bits).
constexpr int kStatusAddr = model::kRegCount;
}  // namespace

RtlChip::RtlChip(Build build) : backend_(build == Build::kTraced ? make_traced_backend() : make_fast_backend()) {}

RtlChip::~RtlChip() = default;

void RtlChip::reset() { backend_->reset(); }
bool RtlChip::write_reg(int addr, std::int64_t raw) { return backend_->write_reg(addr, raw); }
std::int64_t RtlChip::read_reg(int addr) { return backend_->read_reg(addr); }
void RtlChip::clear_status() { write_reg(kStatusAddr, 0); }
model::ChipOutput RtlChip::step(const model::ChipInput& in) { return backend_->step(in); }
std::uint64_t RtlChip::cycles() const { return backend_->cycles(); }
std::uint64_t RtlChip::last_sample_cycles() const { return backend_->last_sample_cycles(); }
void RtlChip::trace_open(const std::string& path) { backend_->trace_open(path); }
void RtlChip::set_trace_active(bool on) { backend_->set_trace_active(on); }
void RtlChip::trace_close() { backend_->trace_close(); }

}  // namespace wf::tb
