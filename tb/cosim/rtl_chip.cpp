// RtlChip: drives the verilated wf_top port by port from model/formats/fields.def, so the harness, the
// record and the RTL's port list (one port <field>_i / <field>_o per record field) cannot drift.
#include "tb/cosim/rtl_chip.hpp"

#include "Vwf_top.h"
#include "verilated.h"
#include "verilated_fst_c.h"

#include <stdexcept>

namespace wf::tb {

namespace {
/// Cycles after which a sample that never completes is reported as a hang.
constexpr std::uint64_t kMaxCyclesPerSample = 1u << 20;
/// Register address of the status register (write: clears the sticky bits).
constexpr int kStatusAddr = model::kRegCount;
}  // namespace

RtlChip::RtlChip() : ctx_(std::make_unique<VerilatedContext>()) {
  ctx_->traceEverOn(true);
  top_ = std::make_unique<Vwf_top>(ctx_.get(), "wf_top");
  top_->clk_i = 0;
  top_->rst_ni = 1;
  top_->in_valid_i = 0;
  top_->out_ready_i = 1;
  top_->reg_req_i = 0;
  top_->eval();
  reset();
}

RtlChip::~RtlChip() {
  trace_close();
  top_->final();
}

void RtlChip::tick() {
  top_->clk_i = 1;
  top_->eval();
  if (fst_ && trace_active_) fst_->dump(ctx_->time());
  ctx_->timeInc(1);
  top_->clk_i = 0;
  top_->eval();
  if (fst_ && trace_active_) fst_->dump(ctx_->time());
  ctx_->timeInc(1);
  ++cycles_;
}

void RtlChip::reset() {
  top_->rst_ni = 0;
  top_->eval();
  tick();
  tick();
  top_->rst_ni = 1;
  top_->eval();
  tick();
}

bool RtlChip::write_reg(int addr, std::int64_t raw) {
  top_->reg_req_i = 1;
  top_->reg_we_i = 1;
  top_->reg_addr_i = static_cast<std::uint8_t>(addr);
  top_->reg_wdata_i = static_cast<std::uint32_t>(to_port(raw, 32));
  top_->eval();
  const bool err = top_->reg_err_o != 0;
  tick();
  top_->reg_req_i = 0;
  top_->reg_we_i = 0;
  top_->eval();
  return err;
}

std::int64_t RtlChip::read_reg(int addr) {
  top_->reg_req_i = 1;
  top_->reg_we_i = 0;
  top_->reg_addr_i = static_cast<std::uint8_t>(addr);
  top_->eval();
  const std::uint32_t data = top_->reg_rdata_o;
  tick();
  top_->reg_req_i = 0;
  top_->eval();
  return static_cast<std::int32_t>(data);
}

void RtlChip::clear_status() { write_reg(kStatusAddr, 0); }

model::ChipOutput RtlChip::step(const model::ChipInput& in) {
  model::ChipRecord rec;
  rec.in = in;
  // Inputs: every In field of fields.def drives port <name>_i with its format's width.
#define WF_DRIVE_In(N, F, M) top_->N##_i = to_port(rec.M, model::fmts::F::info.w);
#define WF_DRIVE_Out(N, F, M)
#define WF_FIELD(N, F, D, M) WF_DRIVE_##D(N, F, M)
#include "model/formats/fields.def"
#undef WF_FIELD
#undef WF_DRIVE_In
#undef WF_DRIVE_Out
  top_->in_valid_i = 1;
  top_->eval();
  const std::uint64_t start = cycles_;
  while (top_->in_ready_o == 0) {
    tick();
    if (cycles_ - start > kMaxCyclesPerSample) throw std::runtime_error("wf_top: input never accepted");
  }
  tick();  // the handshake cycle
  top_->in_valid_i = 0;
  top_->eval();
  const std::uint64_t accepted = cycles_;
  while (top_->out_valid_o == 0) {
    tick();
    if (cycles_ - accepted > kMaxCyclesPerSample) throw std::runtime_error("wf_top: no output");
  }
  last_sample_cycles_ = cycles_ - accepted + 1;
  // Outputs: every Out field of fields.def is read from port <name>_o, sign-extended per its format.
#define WF_READ_Out(N, F, M) \
  rec.M = sign_extend(top_->N##_o, model::fmts::F::info.w, model::fmts::F::info.is_signed);
#define WF_READ_In(N, F, M)
#define WF_FIELD(N, F, D, M) WF_READ_##D(N, F, M)
#include "model/formats/fields.def"
#undef WF_FIELD
#undef WF_READ_In
#undef WF_READ_Out
  tick();  // output handshake (out_ready_i is held high)
  return rec.out;
}

void RtlChip::trace_open(const std::string& path) {
  trace_close();
  fst_ = std::make_unique<VerilatedFstC>();
  top_->trace(fst_.get(), 99);
  fst_->open(path.c_str());
  trace_active_ = false;
}

void RtlChip::trace_close() {
  if (fst_) {
    fst_->close();
    fst_.reset();
  }
}

}  // namespace wf::tb
