// wf_mul: the datapath's one shared signed multiplier. Every block drives its operands through wf_top's
// operand mux while it is the active block, one product per cycle (an iterative datapath: docs/rtl.md).
// Products are exact (MulW + MulW bits), as fixed-point products are before their cast.
module wf_mul #(
  parameter int MulW = wf_formats_pkg::MulW
) (
  input  logic signed [MulW-1:0]   a_i,
  input  logic signed [MulW-1:0]   b_i,
  output logic signed [2*MulW-1:0] p_o
);
  assign p_o = (2 * MulW)'(a_i) * (2 * MulW)'(b_i);
endmodule
