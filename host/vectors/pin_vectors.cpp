// Pin states of wf_chip from a chip trace. The strobe of every compared bit is the last cycle of the SCK
// low phase before the rising edge the master samples MISO on (docs/chip-pins.md, "Timing"), so the
// vectors hold for any chip that meets the protocol, whatever its internal latency within that phase.
#include "host/vectors/pin_vectors.hpp"

#include "model/formats/chip_pins.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace wf::host {

namespace {

using model::ChipBit;
using model::Cmd;

/// Expected value of one MISO byte (nullopt = not compared).
using ExpectByte = std::optional<std::uint8_t>;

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

/// Accumulates pin cycles: the master's side of the SPI protocol.
class Master {
 public:
  explicit Master(const VectorSettings& s) : s_(s) {}

  /// n cycles with the current pin states and nothing compared.
  void idle(int n) {
    for (int k = 0; k < n; ++k) tick(std::nullopt, std::nullopt);
  }
  /// Sets the reset pin (active low).
  void reset(bool asserted) { set(InPin::kRstN, !asserted); }

  /// One transaction: CS low, mosi bytes MSB first, expecting miso bytes and (if set) the irq level at
  /// every strobe, CS high, gap.
  void transaction(const std::vector<std::uint8_t>& mosi, const std::vector<ExpectByte>& miso,
                   std::optional<bool> irq) {
    const int h = s_.clk_per_sck_half;
    set(InPin::kCsN, false);
    for (std::size_t b = 0; b < mosi.size(); ++b) {
      for (int i = model::kByteBits - 1; i >= 0; --i) {
        set(InPin::kMosi, ((mosi[b] >> i) & 1u) != 0);
        idle(h - 1);
        const ExpectByte e = b < miso.size() ? miso[b] : std::nullopt;
        tick(e ? std::optional<bool>(((*e >> i) & 1u) != 0) : std::nullopt, irq);  // strobe before the rise
        set(InPin::kSck, true);
        idle(h);
        set(InPin::kSck, false);
      }
    }
    idle(h);
    set(InPin::kCsN, true);
    set(InPin::kMosi, false);
    idle(s_.cs_gap_cycles);
    ++transactions_;
  }

  std::vector<PinCycle> cycles;  ///< everything so far
  /// Transactions so far.
  std::size_t transactions() const { return transactions_; }

 private:
  void set(InPin p, bool v) {
    const auto m = static_cast<std::uint8_t>(1u << static_cast<int>(p));
    in_ = v ? static_cast<std::uint8_t>(in_ | m) : static_cast<std::uint8_t>(in_ & ~m);
  }
  void tick(std::optional<bool> miso, std::optional<bool> irq) {
    PinCycle c;
    c.in = in_;
    if (miso) {
      c.mask |= 1u << static_cast<int>(OutPin::kMiso);
      if (*miso) c.expect |= 1u << static_cast<int>(OutPin::kMiso);
    }
    if (irq) {
      c.mask |= 1u << static_cast<int>(OutPin::kIrq);
      if (*irq) c.expect |= 1u << static_cast<int>(OutPin::kIrq);
    }
    cycles.push_back(c);
  }

  const VectorSettings& s_;
  std::uint8_t in_ = static_cast<std::uint8_t>(1u << static_cast<int>(InPin::kCsN));  // CS high, reset low
  std::size_t transactions_ = 0;
};

}  // namespace

VectorSet build_vectors(const model::Trace& trace, const VectorSettings& s) {
  if (s.clk_per_sck_half < model::kClkPerSckHalf) {
    throw std::invalid_argument("clk_per_sck_half must be at least " + std::to_string(model::kClkPerSckHalf));
  }
  if (s.cs_gap_cycles < model::kClkPerSckHalf || s.reset_cycles < 1 || s.sample_wait_cycles < 1) {
    throw std::invalid_argument("cs_gap_cycles, reset_cycles or sample_wait_cycles too small");
  }
  const std::uint8_t idle_status = bit(ChipBit::InFree) | bit(ChipBit::RegIdle);
  const std::uint8_t out_status = idle_status | bit(ChipBit::OutAvail);
  Master m(s);
  m.reset(true);
  m.idle(s.reset_cycles);
  m.reset(false);
  m.idle(s.cs_gap_cycles);

  for (int k = 0; k < model::kRegCount; ++k) {
    std::vector<std::uint8_t> tx{static_cast<std::uint8_t>(Cmd::WriteReg), static_cast<std::uint8_t>(k)};
    for (int b = 0; b < model::kRegValueBytes; ++b) tx.push_back(slot_byte(trace.regs[k], model::kRegValueBytes, b));
    m.transaction(tx, {idle_status}, false);
  }
  if (s.read_back_regs) {
    for (int k = 0; k < model::kRegCount; ++k) {
      std::vector<std::uint8_t> tx{static_cast<std::uint8_t>(Cmd::ReadReg), static_cast<std::uint8_t>(k)};
      std::vector<ExpectByte> rx{idle_status, std::nullopt};
      for (int b = 0; b < model::kRegValueBytes; ++b) {
        tx.push_back(0);
        rx.emplace_back(slot_byte(trace.regs[k], model::kRegValueBytes, b));
      }
      m.transaction(tx, rx, false);
    }
  }
  VectorSet v;
  v.program_cycles = m.cycles.size();

  const std::size_t n =
      s.max_samples == 0 ? trace.records.size() : std::min(s.max_samples, trace.records.size());
  for (std::size_t i = 0; i < n; ++i) {
    const model::ChipRecord& r = trace.records[i];
    std::vector<std::uint8_t> tx{static_cast<std::uint8_t>(Cmd::WriteIn)};
    append_record(tx, r, false);
    m.transaction(tx, {idle_status}, false);
    m.idle(s.sample_wait_cycles);
    std::vector<std::uint8_t> expect_out;
    append_record(expect_out, r, true);
    std::vector<std::uint8_t> rd(1 + expect_out.size(), 0);
    rd[0] = static_cast<std::uint8_t>(Cmd::ReadOut);
    std::vector<ExpectByte> rx{out_status};
    for (const std::uint8_t b : expect_out) rx.emplace_back(b);
    m.transaction(rd, rx, true);
  }
  v.samples = n;
  v.transactions = m.transactions();
  v.cycles = std::move(m.cycles);
  return v;
}

}  // namespace wf::host
