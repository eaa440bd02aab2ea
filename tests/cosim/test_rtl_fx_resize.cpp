// wf_fx_resize (the RTL's one fixed-point cast) against SystemC's sc_fix, the semantics docs/fx.md and
// docs/rtl.md name: every quantization and overflow mode, three shift geometries, random and edge inputs.
#include <gtest/gtest.h>
#include <systemc.h>

#include "Vwf_fx_resize_bank.h"
#include "verilated.h"

#include "model/fx/modes.hpp"

#include <array>
#include <iterator>
#include <cmath>
#include <cstdint>
#include <random>

namespace {

/// One cast geometry of the bank: input and output word/fraction lengths.
struct Geometry {
  int in_w, in_f, out_w, out_f;
};

constexpr std::array<Geometry, 3> kGeometries{{{24, 12, 10, 4}, {24, 12, 16, 11}, {12, 2, 16, 6}}};
constexpr std::array<sc_dt::sc_q_mode, 7> kQuant{sc_dt::SC_TRN,      sc_dt::SC_RND,
                                                 sc_dt::SC_RND_CONV, sc_dt::SC_TRN_ZERO,
                                                 sc_dt::SC_RND_ZERO, sc_dt::SC_RND_MIN_INF,
                                                 sc_dt::SC_RND_INF};
constexpr std::array<sc_dt::sc_o_mode, 4> kOvf{sc_dt::SC_WRAP, sc_dt::SC_SAT, sc_dt::SC_SAT_SYM,
                                               sc_dt::SC_SAT_ZERO};
// Index k of kQuant / kOvf is the mode with code k (model/fx/modes.hpp, exported as wf_formats_pkg codes).
static_assert(static_cast<int>(wf::fx::Quant::RND_CONV) == 2 && static_cast<int>(wf::fx::Quant::RND_INF) == 6 &&
              static_cast<int>(wf::fx::Ovf::SAT_SYM) == 2 && static_cast<int>(wf::fx::Ovf::SAT_ZERO) == 3);
static_assert(std::size(wf::fx::all_quant) == kQuant.size() && std::size(wf::fx::all_ovf) == kOvf.size());
constexpr int kModes = static_cast<int>(kQuant.size() * kOvf.size());

/// Sign-extends the low `width` bits of `v`.
std::int64_t sext(std::uint64_t v, int width) {
  const std::uint64_t m = std::uint64_t{1} << (width - 1);
  v &= (std::uint64_t{1} << width) - 1;
  return static_cast<std::int64_t>(v ^ m) - static_cast<std::int64_t>(m);
}

/// sc_fix reference: raw input code -> raw output code and overflow flag.
std::pair<std::int64_t, bool> reference(const Geometry& g, int q, int o, std::int64_t raw) {
  sc_dt::sc_fix in(g.in_w, g.in_w - g.in_f, sc_dt::SC_TRN, sc_dt::SC_WRAP);
  in = std::ldexp(static_cast<double>(raw), -g.in_f);
  sc_dt::sc_fix out(g.out_w, g.out_w - g.out_f, kQuant[static_cast<std::size_t>(q)],
                    kOvf[static_cast<std::size_t>(o)]);
  out = in;
  const auto code = static_cast<std::int64_t>(std::ldexp(out.to_double(), g.out_f));
  return {code, out.overflow_flag()};
}

class FxResizeBank : public ::testing::Test {
 protected:
  /// Drives one configuration and input through the verilated bank; returns raw output and flag.
  std::pair<std::int64_t, bool> rtl(int cfg, std::int64_t raw) {
    dut_.cfg_i = static_cast<std::uint8_t>(cfg);
    dut_.in_i = static_cast<std::uint32_t>(raw) & 0xFFFFFFu;
    dut_.eval();
    return {sext(dut_.out_o, 16), dut_.ovf_o != 0};
  }

  void check(int geom, int q, int o, std::int64_t raw) {
    const Geometry& g = kGeometries[static_cast<std::size_t>(geom)];
    const auto [want, want_ovf] = reference(g, q, o, raw);
    const auto [got, got_ovf] = rtl(geom * kModes + o * static_cast<int>(kQuant.size()) + q, raw);
    ASSERT_EQ(got, want) << "geom " << geom << " quant " << q << " ovf " << o << " in " << raw;
    ASSERT_EQ(got_ovf, want_ovf) << "flag: geom " << geom << " quant " << q << " ovf " << o
                                 << " in " << raw;
  }

  VerilatedContext ctx_;
  Vwf_fx_resize_bank dut_{&ctx_};
};

TEST_F(FxResizeBank, EdgeCodesEveryMode) {
  for (int geom = 0; geom < 3; ++geom) {
    const int w = kGeometries[static_cast<std::size_t>(geom)].in_w;
    const std::int64_t lo = -(std::int64_t{1} << (w - 1));
    const std::int64_t hi = (std::int64_t{1} << (w - 1)) - 1;
    for (int q = 0; q < static_cast<int>(kQuant.size()); ++q) {
      for (int o = 0; o < static_cast<int>(kOvf.size()); ++o) {
        for (std::int64_t d = 0; d < 600; ++d) {
          check(geom, q, o, lo + d);
          check(geom, q, o, hi - d);
          check(geom, q, o, d - 300);
        }
      }
    }
  }
}

TEST_F(FxResizeBank, RandomCodesEveryMode) {
  std::mt19937_64 rng(7);
  for (int geom = 0; geom < 3; ++geom) {
    const int w = kGeometries[static_cast<std::size_t>(geom)].in_w;
    for (int i = 0; i < 20000; ++i) {
      const std::int64_t raw = sext(rng(), w);
      for (int q = 0; q < static_cast<int>(kQuant.size()); ++q) {
        for (int o = 0; o < static_cast<int>(kOvf.size()); ++o) {
          check(geom, q, o, raw);
        }
      }
    }
  }
}

}  // namespace
