// wf_heading: h = R(q) * e_axis (eq 3.4), one column of the rotation matrix of q, without
// trigonometry. Operation sequence of model/datapath/heading.cpp (docs/model.md, "heading"), the
// homogeneous form: the diagonal component is w^2 +- x^2 +- y^2 +- z^2 (exact, cast from F(2 QuatF)),
// the off-diagonal ones 2 * (a*b +- c*d) (the same integer cast from F(2 QuatF - 1)), so |h| = |q|^2.
// Iterative: 4 + 2 + 2 products on the shared multiplier, 8 cycles. No clip flag: the AHRS hands over a
// normalized q, so |h| = |q|^2 stays far inside Heading (docs/model.md, "heading"); the casts still saturate.
module wf_heading #(
  parameter int QuatW     = wf_formats_pkg::QuatW,
  parameter int QuatF     = wf_formats_pkg::QuatF,
  parameter int HeadW     = wf_formats_pkg::HeadingW,
  parameter int HeadF     = wf_formats_pkg::HeadingF,
  parameter int HeadQuant = wf_formats_pkg::HeadingQuant,
  parameter int HeadOvf   = wf_formats_pkg::HeadingOvf,
  parameter int MulW      = wf_formats_pkg::MulW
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

  // Per step: operand indices (0 w, 1 x, 2 y, 3 z), sign, first / last term of a component. Column a
  // of R(q) (eq 3.4) is computed component by component, c = 0, 1, 2: the diagonal one (c = a) as four
  // squares w w, x x, y y, z z, those of the two other axes subtracted; an off-diagonal one as
  // 2 * (q_i q_j +- w q_k) over the two other indices i < j of {c, a} and the third axis k, added when
  // c follows a cyclically (c = a + 1 mod 3), subtracted otherwise. The diagonal takes 4 steps, the
  // others 2 each: 8 steps.
  logic [1:0] op_a, op_b, comp, axis;
  logic       neg, first, last_term;
  assign axis = (axis_i == 2'd3) ? 2'd2 : axis_i;

  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_decode
    logic [1:0] comp_c;     // the component this step adds to
    logic [1:0] k_c;        // the step's index within its component
    logic [1:0] lo_c, hi_c; // the component's two indices {c, a} as x, y, z (0..2), lo < hi
    logic [1:0] third_c;    // the third axis
    logic [1:0] next_c;     // the axis that follows a cyclically
    logic       diag_c;
    // Component boundaries: the diagonal one is 4 steps long, so the others start after it or before.
    if (step < ((axis == 2'd0) ? 3'd4 : 3'd2)) begin
      comp_c = 2'd0;
      k_c    = step[1:0];
    end else if (step < ((axis == 2'd2) ? 3'd4 : 3'd6)) begin
      comp_c = 2'd1;
      k_c    = (axis == 2'd1) ? 2'(step - 3'd2) : {1'b0, step[0]};
    end else begin
      comp_c = 2'd2;
      k_c    = (axis == 2'd2) ? 2'(step - 3'd4) : {1'b0, step[0]};
    end
    diag_c  = (comp_c == axis);
    lo_c    = (comp_c < axis) ? comp_c : axis;
    hi_c    = (comp_c < axis) ? axis : comp_c;
    third_c = 2'(2'd3 - comp_c - axis);
    next_c  = (axis == 2'd2) ? 2'd0 : 2'(axis + 2'd1);
    if (diag_c) begin
      op_a      = k_c;
      op_b      = k_c;
      neg       = (k_c != 2'd0) && (2'(k_c - 2'd1) != axis);
      first     = (k_c == 2'd0);
      last_term = (k_c == 2'd3);
    end else if (k_c == 2'd0) begin
      op_a      = 2'(lo_c + 2'd1);
      op_b      = 2'(hi_c + 2'd1);
      neg       = 1'b0;
      first     = 1'b1;
      last_term = 1'b0;
    end else begin
      op_a      = 2'd0;
      op_b      = 2'(third_c + 2'd1);
      neg       = (comp_c != next_c);
      first     = 1'b0;
      last_term = 1'b1;
    end
    comp = comp_c;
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
