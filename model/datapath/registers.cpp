// Register file: reset values and clamping of out-of-range writes.
#include "model/datapath/registers.hpp"

#include "model/formats/cast.hpp"

#include <cmath>

namespace wf::model {

namespace {
const RegInfo& info(Reg r) { return kRegs[static_cast<int>(r)]; }

/// Legal bound in raw units: the real bound rounded inward, within the format's range.
std::int64_t bound_raw(double bound, const FormatInfo& f, bool upper) {
  if (bound >= 1e29) return f.max_raw();
  if (bound <= -1e29) return f.min_raw();
  const double scaled = std::ldexp(bound, f.f());
  const double r = upper ? std::floor(scaled) : std::ceil(scaled);
  // r is an integer: the fx conversion in raw units (F = 0) only saturates it to the format.
  const fx::Format raw_units{f.w, f.w, f.is_signed, fx::TRN, f.ovf == Ovf::SAT_SYM ? Ovf::SAT_SYM : Ovf::SAT};
  return fx::from_double_raw<std::int64_t>(r, raw_units).raw;
}
}  // namespace

RegisterFile::RegisterFile() {
  for (int k = 0; k < kRegCount; ++k) {
    bool clipped = false;
    raw_[k] = to_raw(kRegs[k].reset, *kRegs[k].format, clipped);
  }
}

std::int64_t RegisterFile::lo_raw(Reg r) { return bound_raw(info(r).lo, *info(r).format, false); }
std::int64_t RegisterFile::hi_raw(Reg r) { return bound_raw(info(r).hi, *info(r).format, true); }

bool RegisterFile::write(Reg r, std::int64_t raw) {
  const std::int64_t lo = lo_raw(r);
  const std::int64_t hi = hi_raw(r);
  std::int64_t v = raw;
  if (v < lo) v = lo;
  if (v > hi) v = hi;
  raw_[static_cast<int>(r)] = v;
  return v != raw;
}

std::int64_t RegisterFile::raw_of(Reg r, double value, bool& clipped) {
  return to_raw(value, *info(r).format, clipped);
}

bool RegisterFile::write_real(Reg r, double value) {
  bool clipped = false;
  const std::int64_t raw = raw_of(r, value, clipped);
  return write(r, raw) || clipped;
}

double RegisterFile::real(Reg r) const { return to_real(get(r), *info(r).format); }

}  // namespace wf::model
