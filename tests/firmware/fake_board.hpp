#pragma once
// A fake board for host tests: the register-level device models of firmware/sim behind a wf_hal with a
// hand-stepped millisecond clock, a captured output UART and a queued input UART.
#include "firmware/hal/wf_hal.h"
#include "firmware/sim/wf_sim_devices.h"

#include <cstdint>
#include <deque>
#include <vector>

namespace wf::fw::test {

/// One board's worth of fake hardware.
struct FakeBoard {
  wf_sim_devices dev{};
  std::uint32_t now_ms = 0;
  std::vector<std::uint8_t> tx;   ///< bytes the firmware wrote to its output UART
  std::deque<std::uint8_t> rx;    ///< bytes waiting on its input UART
  bool free_running = false;      ///< each clock read advances 1 ms (lets busy-waits in init end)
  wf_hal hal{};

  FakeBoard() {
    wf_sim_devices_init(&dev);
    hal.ctx = this;
    hal.i2c_transfer = [](void* c, std::uint8_t a, const std::uint8_t* w, std::uint8_t nw, std::uint8_t* r,
                          std::uint8_t nr) { return wf_sim_i2c(&self(c)->dev, a, w, nw, r, nr); };
    hal.spi_transfer = [](void* c, const std::uint8_t* t, std::uint8_t* r, std::uint8_t n) {
      return wf_sim_spi(&self(c)->dev, t, r, n);
    };
    hal.uart_write = [](void* c, const std::uint8_t* d, std::size_t n) {
      self(c)->tx.insert(self(c)->tx.end(), d, d + n);
    };
    hal.uart_read = [](void* c) -> std::int16_t {
      auto* b = self(c);
      if (b->rx.empty()) return -1;
      const std::uint8_t v = b->rx.front();
      b->rx.pop_front();
      return v;
    };
    hal.millis = [](void* c) {
      auto* b = self(c);
      if (b->free_running) ++b->now_ms;
      return b->now_ms;
    };
  }
  FakeBoard(const FakeBoard&) = delete;
  FakeBoard& operator=(const FakeBoard&) = delete;

 private:
  static FakeBoard* self(void* c) { return static_cast<FakeBoard*>(c); }
};

/// Splits a byte stream into its 0x00-delimited packets (delimiters kept on both sides).
inline std::vector<std::vector<std::uint8_t>> split_packets(const std::vector<std::uint8_t>& bytes) {
  std::vector<std::vector<std::uint8_t>> out;
  std::vector<std::uint8_t> cur;
  for (std::uint8_t b : bytes) {
    if (b == 0) {
      if (!cur.empty()) {
        cur.insert(cur.begin(), 0);
        cur.push_back(0);
        out.push_back(cur);
      }
      cur.clear();
    } else {
      cur.push_back(b);
    }
  }
  return out;
}

}  // namespace wf::fw::test
