// Pin states of wf_chip from a vector script. The strobe of every compared bit is the last cycle of the
// SCK low phase before the rising edge the master samples MISO on (docs/chip-pins.md, "Timing"), so the
// vectors hold for any chip that meets the protocol, whatever its internal latency within that phase.
#include "host/vectors/pin_vectors.hpp"

#include "model/formats/chip_pins.hpp"

#include <algorithm>
#include <stdexcept>

namespace wf::host {

namespace {

using model::ChipBit;
using model::Cmd;

/// Expected value of one MISO byte (nullopt = not compared).
using ExpectByte = std::optional<std::uint8_t>;

constexpr std::uint8_t pin(InPin p) { return static_cast<std::uint8_t>(1u << static_cast<int>(p)); }
constexpr std::uint8_t pin(OutPin p) { return static_cast<std::uint8_t>(1u << static_cast<int>(p)); }
std::uint8_t bit(ChipBit b) { return static_cast<std::uint8_t>(1u << static_cast<int>(b)); }

/// Byte k (MSB first) of a raw value in a slot of n bytes: two's complement, so sign-extension is implied.
std::uint8_t slot_byte(std::int64_t raw, int n, int k) {
  return static_cast<std::uint8_t>((static_cast<std::uint64_t>(raw) >> (model::kByteBits * (n - 1 - k))) & 0xffu);
}

/// Appends the record's input or output fields in their SPI slots.
void append_record(std::vector<std::uint8_t>& bytes, const model::ChipRecord& r, bool output) {
  const auto raw = model::flatten(r);
  const auto slots = model::field_slots();
  for (int f = 0; f < model::kFieldCount; ++f) {
    if (model::kFields[f].output != output) continue;
    for (int k = 0; k < slots[f].bytes; ++k) bytes.push_back(slot_byte(raw[f], slots[f].bytes, k));
  }
}

/// Counts what passes through to the real sink.
class CountingSink : public CycleSink {
 public:
  explicit CountingSink(CycleSink& out) : out_(out) {}
  void cycles(const PinCycle& c, std::size_t n) override {
    out_.cycles(c, n);
    count(c, n);
  }
  void spi_bit(const SpiBit& b, const VectorSettings& s) override {
    out_.spi_bit(b, s);
    for (const PinRun& r : spi_bit_runs(b, s)) count(r.cycle, r.n);
  }
  std::size_t total = 0;     ///< cycles
  std::size_t compared = 0;  ///< cycles with a mask bit

 private:
  void count(const PinCycle& c, std::size_t n) {
    total += n;
    if (c.mask != 0) compared += n;
  }
  CycleSink& out_;
};

/// The master's side of the SPI protocol; tracks the chip-status byte it expects.
class Master {
 public:
  Master(const VectorSettings& s, CycleSink& sink) : s_(s), sink_(sink) {}

  /// n cycles with the current pin states and nothing compared.
  void idle(std::size_t n) {
    if (n > 0) sink_.cycles(PinCycle{in_, 0, 0}, n);
  }
  /// rst_ni low for reset_cycles, released, then a CS gap; the chip is back in its reset state.
  void pin_reset() {
    in_ = pin(InPin::kCsN);  // CS high, SCK and MOSI low, reset asserted
    idle(static_cast<std::size_t>(s_.reset_cycles));
    in_ = static_cast<std::uint8_t>(in_ | pin(InPin::kRstN));
    idle(static_cast<std::size_t>(s_.cs_gap_cycles));
    proto_err_ = false;
  }

  /// One transaction: CS low, mosi bytes MSB first; miso[0] is replaced by the expected chip-status
  /// byte, later entries are expected bytes; irq (if set) expected at every strobe; CS high, gap.
  /// `refused`: the chip flags ProtoErr for it, which the next transaction's status byte shows.
  void transaction(const std::vector<std::uint8_t>& mosi, std::vector<ExpectByte> miso, std::optional<bool> irq,
                   std::uint8_t status, bool refused = false) {
    if (proto_err_) status = static_cast<std::uint8_t>(status | bit(ChipBit::ProtoErr));
    if (miso.empty()) miso.emplace_back();
    miso[0] = status;
    in_ = pin(InPin::kRstN);  // CS low, SCK low
    for (std::size_t b = 0; b < mosi.size(); ++b) {
      const ExpectByte e = b < miso.size() ? miso[b] : std::nullopt;
      for (int i = model::kByteBits - 1; i >= 0; --i) {
        SpiBit sb;
        sb.mosi = ((mosi[b] >> i) & 1u) != 0;
        if (e) sb.miso = ((*e >> i) & 1u) != 0;
        sb.irq = irq;
        sink_.spi_bit(sb, s_);
        in_ = static_cast<std::uint8_t>(pin(InPin::kRstN) | (sb.mosi ? pin(InPin::kMosi) : 0));
      }
    }
    idle(static_cast<std::size_t>(s_.clk_per_sck_half));
    in_ = static_cast<std::uint8_t>(pin(InPin::kRstN) | pin(InPin::kCsN));
    idle(static_cast<std::size_t>(s_.cs_gap_cycles));
    proto_err_ = refused;
    ++transactions_;
  }

  /// Transactions so far.
  std::size_t transactions() const { return transactions_; }

 private:
  const VectorSettings& s_;
  CycleSink& sink_;
  std::uint8_t in_ = pin(InPin::kCsN);  // CS high, reset low
  bool proto_err_ = false;             // the last transaction was refused
  std::size_t transactions_ = 0;
};

}  // namespace

std::array<PinRun, 3> spi_bit_runs(const SpiBit& b, const VectorSettings& s) {
  const auto low = static_cast<std::uint8_t>(pin(InPin::kRstN) | (b.mosi ? pin(InPin::kMosi) : 0));
  PinCycle strobe{low, 0, 0};
  if (b.miso) {
    strobe.mask = static_cast<std::uint8_t>(strobe.mask | pin(OutPin::kMiso));
    if (*b.miso) strobe.expect = static_cast<std::uint8_t>(strobe.expect | pin(OutPin::kMiso));
  }
  if (b.irq) {
    strobe.mask = static_cast<std::uint8_t>(strobe.mask | pin(OutPin::kIrq));
    if (*b.irq) strobe.expect = static_cast<std::uint8_t>(strobe.expect | pin(OutPin::kIrq));
  }
  const auto h = static_cast<std::size_t>(s.clk_per_sck_half);
  return {PinRun{PinCycle{low, 0, 0}, h - 1}, PinRun{strobe, 1},
          PinRun{PinCycle{static_cast<std::uint8_t>(low | pin(InPin::kSck)), 0, 0}, h}};
}

std::vector<VectorStep> trace_script(const model::Trace& trace, const VectorSettings& s) {
  std::vector<VectorStep> script;
  // One step of `kind` per register, in address order, carrying the trace's value.
  const auto every_reg = [&](VectorStep::Kind kind) {
    for (int k = 0; k < model::kRegCount; ++k) {
      VectorStep st;
      st.kind = kind;
      st.addr = k;
      st.raw = trace.regs[static_cast<std::size_t>(k)];
      script.push_back(st);
    }
  };
  every_reg(VectorStep::Kind::kWriteReg);
  if (s.read_back_regs) every_reg(VectorStep::Kind::kReadReg);
  const std::size_t n = s.program_only       ? 0
                        : s.max_samples == 0 ? trace.records.size()
                                             : std::min(s.max_samples, trace.records.size());
  for (std::size_t i = 0; i < n; ++i) {
    VectorStep st;
    st.kind = VectorStep::Kind::kSample;
    st.record = trace.records[i];
    script.push_back(st);
  }
  return script;
}

VectorCounts generate_vectors(const std::vector<VectorStep>& script, const VectorSettings& s, CycleSink& sink) {
  if (s.clk_per_sck_half < model::kClkPerSckHalf) {
    throw std::invalid_argument("clk_per_sck_half must be at least " + std::to_string(model::kClkPerSckHalf));
  }
  if (s.cs_gap_cycles < model::kClkPerSckHalf || s.reset_cycles < 1 || s.sample_wait_cycles < 1) {
    throw std::invalid_argument("cs_gap_cycles, reset_cycles or sample_wait_cycles too small");
  }
  const std::uint8_t idle_status = bit(ChipBit::InFree) | bit(ChipBit::RegIdle);
  const std::uint8_t out_status = idle_status | bit(ChipBit::OutAvail);
  CountingSink counted(sink);
  Master m(s, counted);
  VectorCounts c;
  m.pin_reset();
  bool sampled = false;
  std::vector<std::uint8_t> tx;
  std::vector<ExpectByte> rx;
  for (const VectorStep& st : script) {
    tx.clear();
    rx.clear();
    switch (st.kind) {
      case VectorStep::Kind::kPinReset:
        m.pin_reset();
        break;
      case VectorStep::Kind::kWriteReg:
        tx = {static_cast<std::uint8_t>(Cmd::WriteReg), static_cast<std::uint8_t>(st.addr)};
        for (int b = 0; b < model::kRegValueBytes; ++b) tx.push_back(slot_byte(st.raw, model::kRegValueBytes, b));
        m.transaction(tx, {}, false, idle_status, st.refused);
        break;
      case VectorStep::Kind::kReadReg:
        tx = {static_cast<std::uint8_t>(Cmd::ReadReg), static_cast<std::uint8_t>(st.addr)};
        rx = {std::nullopt, std::nullopt};
        for (int b = 0; b < model::kRegValueBytes; ++b) {
          tx.push_back(0);
          rx.push_back(st.refused ? ExpectByte{} : ExpectByte{slot_byte(st.raw, model::kRegValueBytes, b)});
        }
        m.transaction(tx, rx, false, idle_status, st.refused);
        break;
      case VectorStep::Kind::kSample: {
        if (!sampled) c.program_cycles = counted.total;
        sampled = true;
        tx.push_back(static_cast<std::uint8_t>(Cmd::WriteIn));
        append_record(tx, st.record, false);
        m.transaction(tx, {}, false, idle_status);
        m.idle(static_cast<std::size_t>(s.sample_wait_cycles));
        std::vector<std::uint8_t> expect_out;
        append_record(expect_out, st.record, true);
        tx.assign(1 + expect_out.size(), 0);
        tx[0] = static_cast<std::uint8_t>(Cmd::ReadOut);
        rx.emplace_back();
        for (const std::uint8_t b : expect_out) rx.emplace_back(b);
        m.transaction(tx, rx, true, out_status);
        ++c.samples;
        break;
      }
    }
  }
  if (!sampled) c.program_cycles = counted.total;
  c.cycles = counted.total;
  c.compare_cycles = counted.compared;
  c.transactions = m.transactions();
  return c;
}

namespace {

/// Keeps every cycle in memory.
class CollectingSink : public CycleSink {
 public:
  explicit CollectingSink(std::vector<PinCycle>& out) : out_(out) {}
  void cycles(const PinCycle& c, std::size_t n) override { out_.insert(out_.end(), n, c); }

 private:
  std::vector<PinCycle>& out_;
};

}  // namespace

VectorSet build_vectors(const model::Trace& trace, const VectorSettings& s) {
  VectorSet v;
  CollectingSink sink(v.cycles);
  v.counts = generate_vectors(trace_script(trace, s), s, sink);
  return v;
}

}  // namespace wf::host
