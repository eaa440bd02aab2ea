#pragma once
// VerilatedBackend<V, Fst>: RtlBackend over one verilated class V (Vwf_top or Vwf_top_traced), with
// Fst = VerilatedFstC for the traced build or NoTrace for the fast one. Included only by the two
// backend translation units, each after its own verilated header. Drives the ports from
// model/formats/fields.def, so the harness, the record and the RTL's port list (one port <field>_i /
// <field>_o per record field) cannot drift. A cycle is the rising-edge evaluation and, in the traced
// build, the falling-edge one (tick()); tracing and simulation time exist only in the traced build.
#include "model/formats/formats.hpp"
#include "tb/cosim/rtl_backend.hpp"
#include "tb/cosim/rtl_chip.hpp"

#include "verilated.h"

#include <memory>
#include <stdexcept>
#include <type_traits>

namespace wf::tb {

/// Stand-in for VerilatedFstC in the fast build (no tracing compiled in).
struct NoTrace {};

/// RtlBackend over verilated class V; Fst is VerilatedFstC (traced build) or NoTrace (fast build).
template <class V, class Fst>
class VerilatedBackend final : public RtlBackend {
  static constexpr bool kTraced = !std::is_same_v<Fst, NoTrace>;
  /// Cycles after which a sample that never completes is reported as a hang.
  static constexpr std::uint64_t kMaxCyclesPerSample = 1u << 20;

 public:
  /// Verilator 5's scheduler keeps the clock's last seen level in this root member (tick() sets it
  /// instead of evaluating the falling edge); with another Verilator every cycle evaluates both edges.
  static constexpr bool kCanSkipFallingEval = requires(V& v) { v.rootp->__Vtrigrprev__TOP__clk_i = 0; };

  VerilatedBackend() : ctx_(std::make_unique<VerilatedContext>()) {
    if constexpr (kTraced) ctx_->traceEverOn(true);
    top_ = std::make_unique<V>(ctx_.get(), "wf_top");
    top_->clk_i = 0;
    top_->rst_ni = 1;
    top_->in_valid_i = 0;
    top_->out_ready_i = 1;
    top_->reg_req_i = 0;
    top_->eval();
    reset();
  }
  ~VerilatedBackend() override {
    trace_close();
    top_->final();
  }

  void reset() override {
    top_->rst_ni = 0;
    top_->eval();
    tick();
    tick();
    top_->rst_ni = 1;
    top_->eval();
    tick();
  }

  bool write_reg(int addr, std::int64_t raw) override {
    top_->reg_req_i = 1;
    top_->reg_we_i = 1;
    top_->reg_addr_i = static_cast<std::uint8_t>(addr);
    top_->reg_wdata_i = static_cast<std::uint32_t>(to_port(raw, 32));
    top_->eval();
    const bool err = top_->reg_err_o != 0;
    tick();  // the write is taken ...
    top_->reg_req_i = 0;
    top_->reg_we_i = 0;
    tick();  // ... and applied at the next edge
    return err;
  }

  std::int64_t read_reg(int addr) override {
    top_->reg_req_i = 1;
    top_->reg_we_i = 0;
    top_->reg_addr_i = static_cast<std::uint8_t>(addr);
    top_->eval();
    const std::uint32_t data = top_->reg_rdata_o;
    tick();
    top_->reg_req_i = 0;
    return static_cast<std::int32_t>(data);
  }

  model::ChipOutput step(const model::ChipInput& in) override {
    model::ChipRecord rec;
    rec.in = in;
    drive_inputs(rec);
    top_->in_valid_i = 1;
    // The input is accepted at the first rising edge in StIdle (in_ready_o is a state decode).
    const std::uint64_t start = cycles_;
    top_->eval();
    while (top_->in_ready_o == 0) {
      tick();
      if (cycles_ - start > kMaxCyclesPerSample) throw std::runtime_error("wf_top: input never accepted");
    }
    tick();  // the handshake cycle
    top_->in_valid_i = 0;
    const std::uint64_t accepted = cycles_;
    while (top_->out_valid_o == 0) {
      tick();
      if (cycles_ - accepted > kMaxCyclesPerSample) throw std::runtime_error("wf_top: no output");
    }
    last_sample_cycles_ = cycles_ - accepted + 1;
    read_outputs(rec);
    tick();  // output handshake (out_ready_i is held high)
    return rec.out;
  }

  std::uint64_t cycles() const override { return cycles_; }
  std::uint64_t last_sample_cycles() const override { return last_sample_cycles_; }

  void trace_open(const std::string& path) override {
    if constexpr (kTraced) {
      trace_close();
      fst_ = std::make_unique<Fst>();
      top_->trace(fst_.get(), kTraceLevels);
      fst_->open(path.c_str());
      trace_active_ = false;
    } else {
      throw std::logic_error("the fast RTL build has no tracing compiled in (use RtlChip::Build::kTraced): " + path);
    }
  }
  void set_trace_active(bool on) override { trace_active_ = on; }
  void trace_close() override {
    if constexpr (kTraced) {
      if (fst_) {
        fst_->close();
        fst_.reset();
      }
    }
  }

 private:
  /// Hierarchy depth traced: all of it.
  static constexpr int kTraceLevels = 99;

  void tick() {
    top_->clk_i = 1;
    top_->eval();
    if constexpr (kTraced) dump();
    top_->clk_i = 0;
    if constexpr (!kTraced && kCanSkipFallingEval) {
      // Nothing in wf_top is sensitive to the falling edge or to the clock's level, so the falling-edge
      // evaluation would only recompute the input logic for unchanged inputs and note the new clock
      // level for edge detection. Note the level only; every input change is evaluated by the next
      // eval() (each port access of this class follows one; docs/rtl.md, "Co-simulation speed").
      top_->rootp->__Vtrigrprev__TOP__clk_i = 0;
    } else {
      top_->eval();
    }
    if constexpr (kTraced) dump();
    ++cycles_;
  }

  void dump() {
    if (fst_ && trace_active_) fst_->dump(ctx_->time());
    ctx_->timeInc(1);
  }

  /// Every In field of fields.def drives port <name>_i with its format's width.
  void drive_inputs(const model::ChipRecord& rec) {
#define WF_DRIVE_In(N, F, M) top_->N##_i = to_port(rec.M, model::fmts::F::info.w);
#define WF_DRIVE_Out(N, F, M)
#define WF_FIELD(N, F, D, M) WF_DRIVE_##D(N, F, M)
#include "model/formats/fields.def"
#undef WF_FIELD
#undef WF_DRIVE_In
#undef WF_DRIVE_Out
  }

  /// Every Out field of fields.def is read from port <name>_o, sign-extended per its format.
  void read_outputs(model::ChipRecord& rec) const {
#define WF_READ_Out(N, F, M) \
  rec.M = sign_extend(top_->N##_o, model::fmts::F::info.w, model::fmts::F::info.is_signed);
#define WF_READ_In(N, F, M)
#define WF_FIELD(N, F, D, M) WF_READ_##D(N, F, M)
#include "model/formats/fields.def"
#undef WF_FIELD
#undef WF_READ_In
#undef WF_READ_Out
  }

  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<V> top_;
  std::unique_ptr<std::conditional_t<kTraced, Fst, int>> fst_;
  bool trace_active_ = false;
  std::uint64_t cycles_ = 0;
  std::uint64_t last_sample_cycles_ = 0;
};

}  // namespace wf::tb
