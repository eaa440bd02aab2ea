#pragma once
// The width of the shared multiplier (rtl/wf_mul.sv, MulW x MulW -> 2*MulW bits, exact), derived from the
// formats: every value any block puts on its operands is listed here once, with the signed width it needs;
// MulW is the widest of them plus the knob MulSpareBits. The generator exports it as wf_formats_pkg::MulW
// (rtl/wf_top.sv uses it; docs/model.md, "Knobs"). A block sign-extends each operand to MulW bits, so
// MulW must hold every value exactly: no narrower, and any wider bit only repeats the sign.
#include "model/formats/formats.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace wf::model {

/// What of a format reaches the multiplier.
enum class MulOperandKind : std::uint8_t {
  kWord,  ///< a raw word of the format (its W bits, one more when unsigned: the operand is signed)
  kOne,   ///< the constant 1.0 in the format's LSB, 2^F, positive: F + 2 signed bits
};

/// One operand source of the shared multiplier.
struct MulOperand {
  std::string_view format;  ///< format name (formats.def)
  MulOperandKind kind;      ///< the word or the constant one
  int extra_bits;           ///< bits beyond the word: a sum's carry, a magnitude's extra bit
  const char* where;        ///< the RTL that drives it
};

/// Every operand of the shared multiplier, read from each block's operand mux (rtl/wf_*.sv).
inline constexpr MulOperand kMulOperands[] = {
    // wf_calib: S * raw (eq 3.3).
    {"MagScale", MulOperandKind::kWord, 0, "wf_calib: soft-iron element S"},
    {"ImuRaw", MulOperandKind::kWord, 0, "wf_calib: raw magnetometer code"},
    // wf_ahrs: the 22-entry operand register file holds Unit, CrossGM, HalfAngle and Quat values.
    {"Unit", MulOperandKind::kWord, 0, "wf_ahrs: register file (unit vectors, feedback)"},
    {"CrossGM", MulOperandKind::kWord, 0, "wf_ahrs: register file (gravity x magnetometer)"},
    {"HalfAngle", MulOperandKind::kWord, 0, "wf_ahrs: register file (half angle theta)"},
    {"Quat", MulOperandKind::kWord, 0, "wf_ahrs: register file (q, q + q (x) theta)"},
    {"ImuCal", MulOperandKind::kWord, 0, "wf_ahrs: calibrated gyroscope; its normalization: acceleration"},
    {"MagCal", MulOperandKind::kWord, 0, "wf_ahrs: calibrated magnetometer"},
    {"GyroScale", MulOperandKind::kWord, 0, "wf_ahrs: per-axis gyroscope scale"},
    {"GainDt", MulOperandKind::kWord, 0, "wf_ahrs: gain * dt of this sample"},
    {"Unit", MulOperandKind::kWord, 1, "wf_ahrs: fb_acc + fb_mag, a sum of two Unit values (one carry bit)"},
    {"HalfAngle", MulOperandKind::kOne, 0, "wf_ahrs: OK2P31, q aligned to q (x) theta's LSB"},
    // wf_heading: products of quaternion components.
    {"Quat", MulOperandKind::kWord, 0, "wf_heading: quaternion components"},
    // wf_flow_accum: sum * (1/n), then mean * dx_coef.
    {"CountSum", MulOperandKind::kWord, 0, "wf_flow_accum: sum of the in-contact dx"},
    {"Recip", MulOperandKind::kWord, 0, "wf_flow_accum: 1/n"},
    {"CountMean", MulOperandKind::kWord, 0, "wf_flow_accum: mean dx"},
    {"DxCoef", MulOperandKind::kWord, 0, "wf_flow_accum: dx_coef"},
    // wf_fusion: D_mx * direction, slope * |D_mx|, alpha * innovation.
    {"Dmx", MulOperandKind::kWord, 0, "wf_fusion: D_mx"},
    {"Unit", MulOperandKind::kWord, 0, "wf_fusion: direction (heading or host moment, Unit)"},
    {"AlphaSlope", MulOperandKind::kWord, 0, "wf_fusion: alpha slope"},
    {"Dmx", MulOperandKind::kWord, 1, "wf_fusion: |D_mx| (the most negative D_mx's magnitude needs one bit more)"},
    {"Alpha", MulOperandKind::kWord, 0, "wf_fusion: alpha"},
    {"Innov", MulOperandKind::kWord, 0, "wf_fusion: innovation"},
    {"FixMoment", MulOperandKind::kWord, 0, "wf_fusion: its normalization's squares of the host moment"},
    // wf_normalize (one in wf_ahrs, one in wf_fusion): squares of its input (listed above with the blocks),
    // the Newton products, the output products.
    {"IsqrtMant", MulOperandKind::kWord, 0, "wf_normalize: mantissa m (unsigned, zero-extended)"},
    {"IsqrtY", MulOperandKind::kWord, 0, "wf_normalize: Newton iterate y and temporaries s', h"},
    {"Unit", MulOperandKind::kWord, 0, "wf_normalize: v_i / 2^s in Unit"},
};

/// Signed bits an operand needs in the formats (nothing when its format is missing).
constexpr std::optional<int> mul_operand_bits(std::span<const FormatInfo> formats, const MulOperand& op) {
  for (const FormatInfo& f : formats) {
    if (op.format != f.name) continue;
    const int base = op.kind == MulOperandKind::kOne ? f.f() + 2 : f.w + (f.is_signed ? 0 : 1);
    return base + op.extra_bits;
  }
  return std::nullopt;
}

/// The widest operand's signed bits over kMulOperands (0 when a format is missing).
constexpr int widest_mul_operand(std::span<const FormatInfo> formats) {
  int widest = 0;
  for (const MulOperand& op : kMulOperands) {
    const std::optional<int> bits = mul_operand_bits(formats, op);
    if (!bits) return 0;
    widest = *bits > widest ? *bits : widest;
  }
  return widest;
}

/// MulW of a formats set: the widest operand plus the spare bits (knob MulSpareBits). The chip's set: 33
/// operand bits (Unit + carry, |Dmx|, 2^HalfAngle.F) and one spare bit, MulW = 34: the width the first RTL
/// chose by hand, so the chip's netlist and sign-off are unchanged; no product uses the spare bit (a set
/// with MulSpareBits = 0 computes the same products on a 33 x 33 array).
constexpr int mul_width(std::span<const FormatInfo> formats, int spare_bits) {
  return widest_mul_operand(formats) + spare_bits;
}

/// MulW of the compiled set.
inline constexpr int kMulWidth = mul_width(kFormats, knobs::MulSpareBits);

static_assert(kMulWidth > 0, "a format of kMulOperands is missing from the set (model/formats/mul_width.hpp)");

}  // namespace wf::model
