// wf_fx_resize: the one fixed-point cast of the datapath (docs/rtl.md, docs/fx.md). Converts a
// two's-complement value with InF fraction bits and InW total bits into OutW bits with OutF fraction bits,
// with sc_fixed's quantization (Quant) and overflow (Ovf) semantics. Combinational; ovf_o is high exactly
// when the value did not fit and was saturated, zeroed or wrapped.
//
// Mode codes are wf_formats_pkg's (generated from model/fx/modes.hpp, the model's own enum):
//   Quant: QuantTrn (floor), QuantRnd (half toward +inf), QuantRndConv (half to even), QuantTrnZero,
//          QuantRndZero (half toward 0), QuantRndMinInf (half toward -inf), QuantRndInf (half away from 0).
//   Ovf:   OvfWrap, OvfSat, OvfSatSym (range +-max, the most negative code also clips), OvfSatZero (0).
module wf_fx_resize #(
  parameter int InW   = 32,
  parameter int InF   = 16,
  parameter int OutW  = 16,
  parameter int OutF  = 8,
  parameter int Quant = wf_formats_pkg::QuantTrn,
  parameter int Ovf   = wf_formats_pkg::OvfSat
) (
  input  logic signed [InW-1:0]  in_i,
  output logic signed [OutW-1:0] out_o,
  output logic                   ovf_o
);
  // Right shift when the input has more fraction bits than the output, left shift otherwise.
  localparam int Shift  = InF - OutF;
  localparam int ShiftR = (Shift > 0) ? Shift : 0;
  localparam int ShiftL = (Shift < 0) ? -Shift : 0;
  // Bits of the aligned value before rounding: the integer part that survives a right shift (at least
  // the sign), or the whole input plus the zeros of a left shift.
  localparam int AlignW = (ShiftR > 0) ? ((ShiftR < InW) ? (InW - ShiftR) : 1) : (InW + ShiftL);
  // Internal width: the aligned value plus one rounding carry bit, or the output range plus a sign bit,
  // whichever is wider, plus one. No wider: a simulator evaluates every bit of it on every cycle, and
  // the casts of the datapath's wide accumulators then stay within 64 bits.
  localparam int WideW  = ((AlignW + 1 > OutW + 1) ? (AlignW + 1) : (OutW + 1)) + 1;

  logic signed [WideW-1:0] aligned;  // value with OutF fraction bits, before rounding
  logic                    round_up; // add one LSB after the shift

  if (ShiftR > 0) begin : g_right
    logic [ShiftR-1:0] rem;
    logic [ShiftR-1:0] half;
    logic              neg;
    logic              rem_nz;
    logic              rem_gt;
    logic              rem_eq;

    if (ShiftR < InW) begin : g_sel
      assign aligned = WideW'($signed(in_i[InW-1:ShiftR]));
      assign rem     = in_i[ShiftR-1:0];
    end else begin : g_sign
      // Every integer bit is shifted out: the value floors to 0 or -1, the input is the remainder.
      assign aligned = in_i[InW-1] ? '1 : '0;
      assign rem     = ShiftR'(in_i);
    end
    assign half   = ShiftR'(1) << (ShiftR - 1);
    assign neg    = in_i[InW-1];
    assign rem_nz = (rem != '0);
    assign rem_gt = rem[ShiftR-1] & ~rem_eq;  // above half: top bit set, not exactly half
    assign rem_eq = (rem == half);

    // One rounding decision per quantization mode; Quant is a parameter, so this folds to one term.
    assign round_up = (Quant == wf_formats_pkg::QuantRnd)       ? (rem_gt | rem_eq) :
                      (Quant == wf_formats_pkg::QuantRndConv)   ? (rem_gt | (rem_eq & aligned[0])) :
                      (Quant == wf_formats_pkg::QuantTrnZero)   ? (neg & rem_nz) :
                      (Quant == wf_formats_pkg::QuantRndZero)   ? (rem_gt | (rem_eq & neg)) :
                      (Quant == wf_formats_pkg::QuantRndMinInf) ? rem_gt :
                      (Quant == wf_formats_pkg::QuantRndInf)    ? (rem_gt | (rem_eq & ~neg)) :
                      1'b0;  // QuantTrn
  end else begin : g_left
    assign aligned  = WideW'(in_i) <<< ShiftL;
    assign round_up = 1'b0;
  end

  logic signed [WideW-1:0] rounded;
  assign rounded = aligned + WideW'(round_up);

  // Output range and the saturation limits of each overflow mode.
  localparam logic signed [WideW-1:0] Max    = WideW'({1'b0, {(OutW-1){1'b1}}});
  localparam logic signed [WideW-1:0] MinSat = -Max - WideW'(1);
  localparam logic signed [WideW-1:0] MinSym = -Max;

  logic signed [WideW-1:0] lo;
  logic                    too_big;
  logic                    too_small;

  assign lo        = (Ovf == wf_formats_pkg::OvfSatSym) ? MinSym : MinSat;
  assign too_big   = (rounded > Max);
  assign too_small = (rounded < lo);

  assign ovf_o = too_big | too_small;
  assign out_o = (Ovf == wf_formats_pkg::OvfWrap)    ? rounded[OutW-1:0] :
                 (Ovf == wf_formats_pkg::OvfSatZero) ? (ovf_o ? '0 : rounded[OutW-1:0]) :
                 too_big                             ? Max[OutW-1:0] :
                 too_small                           ? lo[OutW-1:0] :
                 rounded[OutW-1:0];
endmodule
