// SystemC reference helpers for the fx differential tests: mode mapping, exact value transfer, counters.
#pragma once

#include <systemc.h>

#include <cstdint>
#include <string>

#include "model/fx/fx.hpp"

namespace wf::fx::test {

/// Number of individual comparisons made against SystemC in this run (printed by sc_main).
inline std::uint64_t& check_count() {
  static std::uint64_t n = 0;
  return n;
}

/// SystemC's quantization mode with the same name.
inline sc_dt::sc_q_mode to_sc(Quant q) {
  switch (q) {
    case TRN: return sc_dt::SC_TRN;
    case TRN_ZERO: return sc_dt::SC_TRN_ZERO;
    case RND: return sc_dt::SC_RND;
    case RND_ZERO: return sc_dt::SC_RND_ZERO;
    case RND_MIN_INF: return sc_dt::SC_RND_MIN_INF;
    case RND_INF: return sc_dt::SC_RND_INF;
    case RND_CONV: return sc_dt::SC_RND_CONV;
  }
  return sc_dt::SC_TRN;
}

/// SystemC's overflow mode with the same name.
inline sc_dt::sc_o_mode to_sc(Ovf o) {
  switch (o) {
    case WRAP: return sc_dt::SC_WRAP;
    case SAT: return sc_dt::SC_SAT;
    case SAT_ZERO: return sc_dt::SC_SAT_ZERO;
    case SAT_SYM: return sc_dt::SC_SAT_SYM;
  }
  return sc_dt::SC_WRAP;
}

/// The exact value raw * 2^-frac as a SystemC arbitrary-precision value.
inline sc_dt::sc_fxval exact_sc(i128 raw, int frac) {
  const auto hi = static_cast<sc_dt::int64>(raw >> 64);
  const auto lo = static_cast<sc_dt::uint64>(static_cast<u128>(raw) & ~std::uint64_t(0));
  sc_dt::sc_fxval v(hi);
  v = (v << 64) + sc_dt::sc_fxval(lo);
  return frac >= 0 ? sc_dt::sc_fxval(v >> frac) : sc_dt::sc_fxval(v << -frac);
}

/// A SystemC number of format f (sc_fix or sc_ufix) with f's modes; assignment casts.
struct sc_num {
  explicit sc_num(const Format& f)
      : fmt(f), s(f.w, f.i, to_sc(f.q), to_sc(f.o)), u(f.w, f.i, to_sc(f.q), to_sc(f.o)) {}
  /// Casts v into the format; returns the resulting bit pattern (low W bits).
  std::uint64_t assign(const sc_dt::sc_fxval& v) {
    if (fmt.is_signed) {
      s = v;
      return s.range().to_uint64();
    }
    u = v;
    return u.range().to_uint64();
  }
  /// Casts a double into the format; returns the bit pattern.
  std::uint64_t assign(double d) {
    if (fmt.is_signed) {
      s = d;
      return s.range().to_uint64();
    }
    u = d;
    return u.range().to_uint64();
  }
  /// Flags of the last assignment, as fx reports them.
  cast_flags flags() const {
    return fmt.is_signed ? cast_flags{s.overflow_flag(), s.quantization_flag(), false}
                         : cast_flags{u.overflow_flag(), u.quantization_flag(), false};
  }
  /// The current value as an exact sc_fxval.
  sc_dt::sc_fxval value() const { return fmt.is_signed ? sc_dt::sc_fxval(s) : sc_dt::sc_fxval(u); }

  Format fmt;
  sc_dt::sc_fix s;
  sc_dt::sc_ufix u;
};

/// Human-readable format for failure messages.
inline std::string describe(const Format& f) {
  return "<" + std::to_string(f.w) + "," + std::to_string(f.i) + (f.is_signed ? ",s," : ",u,") +
         std::string(name(f.q)) + "," + std::string(name(f.o)) + ">";
}

/// Decimal text of a 128-bit integer, for failure messages.
inline std::string to_string(i128 v) {
  if (v == 0) return "0";
  const bool neg = v < 0;
  u128 m = neg ? -static_cast<u128>(v) : static_cast<u128>(v);
  std::string s;
  while (m != 0) {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(m % 10)));
    m /= 10;
  }
  return neg ? "-" + s : s;
}

}  // namespace wf::fx::test
