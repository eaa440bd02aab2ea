// wf_reg: one setting register. A bus write (32-bit signed raw value) outside [Lo, Hi] is clamped to
// the nearer bound and reported on clamp_o (sticky RegClamp: saturate, never wrap).
// The clamped value is chosen inside the write's enable (the same logic as a clamp feeding an enabled
// flop): a simulator then evaluates it only when a write is applied (docs/rtl.md, "Co-simulation speed").
module wf_reg #(
  parameter int            W      = 32,
  parameter bit            Signed = 1'b1,
  parameter logic [W-1:0]  Reset  = '0,
  parameter logic [W-1:0]  Lo     = '0,
  // All ones written out: Yosys 0.23 reads a parameter default of '1 as 1 (docs/chip-pins.md).
  parameter logic [W-1:0]  Hi     = {W{1'b1}}
) (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               we_i,
  input  logic signed [31:0] wdata_i,
  output logic        [W-1:0] q_o,
  output logic               clamp_o,   // this cycle's write (we_i) is out of range and was clamped
  output logic signed [31:0] rdata_o    // q sign- or zero-extended to the bus
);
  localparam int CW = (W > 32 ? W : 32) + 2;  // compare width: both ranges fit, signed
  // The bounds and the stored value widened to CW bits, signed or not as the format is. Constants and
  // continuous assignments rather than functions: a simulator evaluates a function's temporaries on
  // every clock edge.
  localparam logic signed [CW-1:0] LoExt = Signed ? CW'($signed(Lo)) : CW'($signed({1'b0, Lo}));
  localparam logic signed [CW-1:0] HiExt = Signed ? CW'($signed(Hi)) : CW'($signed({1'b0, Hi}));

  logic signed [CW-1:0] wide;
  logic                 below, above;
  assign wide  = CW'(wdata_i);
  assign below = wide < LoExt;
  assign above = wide > HiExt;

  logic [W-1:0] q_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      q_q <= Reset;
    end else if (we_i) begin
      q_q <= below ? Lo : above ? Hi : W'(wide);
    end
  end

  assign clamp_o = we_i && (below || above);

  logic signed [CW-1:0] q_ext;
  assign q_ext   = Signed ? CW'($signed(q_q)) : CW'($signed({1'b0, q_q}));
  assign q_o     = q_q;
  assign rdata_o = q_ext[31:0];

  // Bits above the bus are sign copies of a value that came from the bus.
  logic unused_q_ext;
  assign unused_q_ext = ^q_ext[CW-1:32];
endmodule
