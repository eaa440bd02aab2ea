#pragma once
// The datapath's register file: raw register values in their formats (model/formats/registers.def).
// Writes outside a register's legal range are clamped to it and reported (sticky RegClamp).
#include "model/formats/formats.hpp"

#include <array>
#include <cstdint>

namespace wf::model {

/// Raw register values of the datapath, indexed by Reg.
class RegisterFile {
 public:
  /// All registers at their reset values.
  RegisterFile();
  /// Writes a raw value; returns true when it was clamped to the register's legal range.
  bool write(Reg r, std::int64_t raw);
  /// Boundary helper: writes a real value (rounded to nearest, then clamped); true when clamped.
  bool write_real(Reg r, double value);
  /// Raw value of a register.
  std::int64_t get(Reg r) const { return raw_[static_cast<int>(r)]; }
  /// Real value of a register (reports only).
  double real(Reg r) const;
  /// A real value in a register's format (rounded to nearest, saturated to the format; `clipped` set when
  /// the format could not hold it). Not yet clamped to the register's legal range: write() does that.
  static std::int64_t raw_of(Reg r, double value, bool& clipped);
  /// Smallest legal raw value of a register.
  static std::int64_t lo_raw(Reg r);
  /// Largest legal raw value of a register.
  static std::int64_t hi_raw(Reg r);

 private:
  std::array<std::int64_t, kRegCount> raw_{};
};

}  // namespace wf::model
