// wf_heading: h = R(q) * e_axis (eq 3.4), one column of the rotation matrix of q, without
// trigonometry. Operation sequence of model/datapath/heading.cpp (docs/model.md, "heading"), the
// homogeneous form: the diagonal component is w^2 +- x^2 +- y^2 +- z^2 (exact, cast from F(2 QuatF)),
// the off-diagonal ones 2 * (a*b +- c*d) (the same integer cast from F(2 QuatF - 1)), so |h| = |q|^2.
// Iterative: 4 + 2 + 2 products on the shared multiplier, 8 cycles. No clip flag: the AHRS hands over a
// normalized q, so |h| = |q|^2 stays far inside Heading (docs/model.md, "heading"); the casts still saturate.
module wf_heading #(
  parameter int QuatW     = 32,
  parameter int QuatF     = 30,
  parameter int HeadW     = 32,
  parameter int HeadF     = 30,
  parameter int HeadQuant = wf_formats_pkg::HeadingQuant,
  parameter int HeadOvf   = wf_formats_pkg::HeadingOvf,
  parameter int MulW      = 34
) (
  input  logic                          clk_i,
  input  logic                          rst_ni,
  input  logic                          start_i,   // q_i and axis_i are held until done_o
  input  logic        [4*QuatW-1:0]     q_i,       // w, x, y, z (Quat raw), element k at [QuatW*k +: QuatW]
  input  logic        [1:0]             axis_i,    // capsule long axis: 0 x, 1 y, 2 (and 3) z
  output logic        [3*HeadW-1:0]     h_o,       // Heading raw x, y, z, valid the cycle after done_o
  output logic                          done_o,
  // shared multiplier
  output logic signed [MulW-1:0]        mul_a_o,
  output logic signed [MulW-1:0]        mul_b_o,
  input  logic signed [2*MulW-1:0]      mul_p_i
);
  localparam int Steps = 8;
  localparam int DiagF = 2 * QuatF;         // w^2 + x^2 - y^2 - z^2: exact products
  localparam int OffF  = 2 * QuatF - 1;     // 2 * (a*b +- c*d): the same integer read as F(2 QuatF - 1)
  localparam int AccW  = 2 * MulW + 2;      // four products

  logic [2:0] step;
  logic       busy;
  logic       last;

  wf_seq #(.Steps(Steps)) u_seq (
    .clk_i, .rst_ni, .start_i,
    .busy_o (busy),
    .step_o (step),
    .done_o (last)
  );

  // Per step: operand indices (0 w, 1 x, 2 y, 3 z), sign, first / last term of a component.
  logic [1:0] op_a, op_b, comp, axis;
  logic       neg, first, last_term;
  assign axis = (axis_i == 2'd3) ? 2'd2 : axis_i;

  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_decode
    logic [1:0] op_a_c;
    logic [1:0] op_b_c;
    logic neg_c;
    logic first_c;
    logic last_term_c;
    logic [1:0] comp_c;
    op_a_c      = 2'd0;
    op_b_c      = 2'd0;
    neg_c       = 1'b0;
    first_c     = 1'b0;
    last_term_c = 1'b0;
    comp_c      = 2'd0;
    case ({axis, step})
      // axis x: diagonal w^2 +- x^2 +- y^2 +- z^2 (F(2 QuatF)), off-diagonal 2 * (...) (F(2 QuatF - 1))
      {2'd0, 3'd0}: begin op_a_c = 2'd0; op_b_c = 2'd0; first_c = 1'b1; comp_c = 2'd0; end
      {2'd0, 3'd1}: begin op_a_c = 2'd1; op_b_c = 2'd1; comp_c = 2'd0; end
      {2'd0, 3'd2}: begin op_a_c = 2'd2; op_b_c = 2'd2; neg_c = 1'b1; comp_c = 2'd0; end
      {2'd0, 3'd3}: begin op_a_c = 2'd3; op_b_c = 2'd3; neg_c = 1'b1; last_term_c = 1'b1; comp_c = 2'd0; end
      {2'd0, 3'd4}: begin op_a_c = 2'd1; op_b_c = 2'd2; first_c = 1'b1; comp_c = 2'd1; end
      {2'd0, 3'd5}: begin op_a_c = 2'd0; op_b_c = 2'd3; last_term_c = 1'b1; comp_c = 2'd1; end
      {2'd0, 3'd6}: begin op_a_c = 2'd1; op_b_c = 2'd3; first_c = 1'b1; comp_c = 2'd2; end
      {2'd0, 3'd7}: begin op_a_c = 2'd0; op_b_c = 2'd2; neg_c = 1'b1; last_term_c = 1'b1; comp_c = 2'd2; end
      // axis y: diagonal w^2 +- x^2 +- y^2 +- z^2 (F(2 QuatF)), off-diagonal 2 * (...) (F(2 QuatF - 1))
      {2'd1, 3'd0}: begin op_a_c = 2'd1; op_b_c = 2'd2; first_c = 1'b1; comp_c = 2'd0; end
      {2'd1, 3'd1}: begin op_a_c = 2'd0; op_b_c = 2'd3; neg_c = 1'b1; last_term_c = 1'b1; comp_c = 2'd0; end
      {2'd1, 3'd2}: begin op_a_c = 2'd0; op_b_c = 2'd0; first_c = 1'b1; comp_c = 2'd1; end
      {2'd1, 3'd3}: begin op_a_c = 2'd1; op_b_c = 2'd1; neg_c = 1'b1; comp_c = 2'd1; end
      {2'd1, 3'd4}: begin op_a_c = 2'd2; op_b_c = 2'd2; comp_c = 2'd1; end
      {2'd1, 3'd5}: begin op_a_c = 2'd3; op_b_c = 2'd3; neg_c = 1'b1; last_term_c = 1'b1; comp_c = 2'd1; end
      {2'd1, 3'd6}: begin op_a_c = 2'd2; op_b_c = 2'd3; first_c = 1'b1; comp_c = 2'd2; end
      {2'd1, 3'd7}: begin op_a_c = 2'd0; op_b_c = 2'd1; last_term_c = 1'b1; comp_c = 2'd2; end
      // axis z: diagonal w^2 +- x^2 +- y^2 +- z^2 (F(2 QuatF)), off-diagonal 2 * (...) (F(2 QuatF - 1))
      {2'd2, 3'd0}: begin op_a_c = 2'd1; op_b_c = 2'd3; first_c = 1'b1; comp_c = 2'd0; end
      {2'd2, 3'd1}: begin op_a_c = 2'd0; op_b_c = 2'd2; last_term_c = 1'b1; comp_c = 2'd0; end
      {2'd2, 3'd2}: begin op_a_c = 2'd2; op_b_c = 2'd3; first_c = 1'b1; comp_c = 2'd1; end
      {2'd2, 3'd3}: begin op_a_c = 2'd0; op_b_c = 2'd1; neg_c = 1'b1; last_term_c = 1'b1; comp_c = 2'd1; end
      {2'd2, 3'd4}: begin op_a_c = 2'd0; op_b_c = 2'd0; first_c = 1'b1; comp_c = 2'd2; end
      {2'd2, 3'd5}: begin op_a_c = 2'd1; op_b_c = 2'd1; neg_c = 1'b1; comp_c = 2'd2; end
      {2'd2, 3'd6}: begin op_a_c = 2'd2; op_b_c = 2'd2; neg_c = 1'b1; comp_c = 2'd2; end
      {2'd2, 3'd7}: begin op_a_c = 2'd3; op_b_c = 2'd3; last_term_c = 1'b1; comp_c = 2'd2; end
      default: begin op_a_c = 2'd0; op_b_c = 2'd0; end
    endcase
    op_a      = op_a_c;
    op_b      = op_b_c;
    neg       = neg_c;
    first     = first_c;
    last_term = last_term_c;
    comp      = comp_c;
  end

  assign mul_a_o = MulW'($signed(q_i[QuatW*op_a +: QuatW]));
  assign mul_b_o = MulW'($signed(q_i[QuatW*op_b +: QuatW]));

  logic signed [AccW-1:0] prod, base, sum;
  logic signed [AccW-1:0] acc_q, acc_d;
  assign prod = AccW'(mul_p_i);
  assign base = first ? '0 : acc_q;
  assign sum  = neg ? (base - prod) : (base + prod);

  logic signed [HeadW-1:0] diag_cast, off_cast;
  logic                    diag_ovf, off_ovf;
  wf_fx_resize #(
    .InW(AccW), .InF(DiagF), .OutW(HeadW), .OutF(HeadF), .Quant(HeadQuant), .Ovf(HeadOvf)
  ) u_cast_diag (
    .in_i  (sum),
    .out_o (diag_cast),
    .ovf_o (diag_ovf)
  );
  wf_fx_resize #(
    .InW(AccW), .InF(OffF), .OutW(HeadW), .OutF(HeadF), .Quant(HeadQuant), .Ovf(HeadOvf)
  ) u_cast_off (
    .in_i  (sum),
    .out_o (off_cast),
    .ovf_o (off_ovf)
  );
  logic                    is_diag;
  logic signed [HeadW-1:0] h_cast;
  logic                    unused_ovf;   // unreachable for a normalized q (header)
  assign is_diag    = (comp == axis);
  assign h_cast     = is_diag ? diag_cast : off_cast;
  assign unused_ovf = diag_ovf ^ off_ovf;

  logic [3*HeadW-1:0]           h_q, h_d;

  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_next
    logic signed [AccW-1:0] acc_d_c;
    logic [3*HeadW-1:0] h_d_c;
    acc_d_c = acc_q;
    h_d_c   = h_q;
    if (busy) begin
      acc_d_c = sum;
      if (last_term) begin
        h_d_c[HeadW*comp +: HeadW] = h_cast;
      end
    end
    acc_d = acc_d_c;
    h_d   = h_d_c;
  end
  // The accumulator and the three components are written in every run before they are read (the
  // fusion runs after this block): no reset value needed (docs/rtl.md, "Flops without reset").
  wf_dff_nr #(.W(AccW + 3 * HeadW)) u_data (
    .clk_i,
    .d_i ({acc_d, h_d}),
    .q_o ({acc_q, h_q})
  );

  assign h_o    = h_q;
  assign done_o = last;
endmodule
