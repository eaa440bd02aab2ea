// wf_normalize: v / |v| with the bit-level inverse square root of model/datapath/normalize.cpp
// (docs/model.md, "Nonlinear step"); reused by the fusion (host moment) and, later, the AHRS.
//   x = sum v_i^2 (exact);  s = ceil(bitlen(x) / 2);  mant = RND(x / 4^s), saturated to IsqrtMant;
//   y = seed[top SeedBits of mant] * 2^(YF - SeedF);  NewtonSteps times:
//     s' = Y(m*y);  u = Y(s'*y);  h = Y((3 - u) / 2);  y = Y(y*h)
//   u_i = Unit(Unit(RND(v_i * 2^UnitF / 2^s)) * y)
// Casts here can never clip (model discards their status), so there is no saturation output.
// Iterative on the shared multiplier: N squares, one shift cycle, 3 * NewtonSteps Newton products,
// N output products; 2N + 1 + 3 * NewtonSteps cycles.
module wf_normalize #(
  parameter int N           = 3,
  parameter int VW          = 32,
  parameter int MantW       = wf_formats_pkg::IsqrtMantW,
  parameter int SeedBits    = wf_formats_pkg::IsqrtSeedBits,
  parameter int SeedW       = wf_formats_pkg::IsqrtSeedW,
  parameter int SeedF       = wf_formats_pkg::IsqrtSeedF,
  parameter int SeedFirst   = wf_formats_pkg::IsqrtSeedFirst,     // table index = top SeedBits of mant - SeedFirst
  parameter int SeedCount   = wf_formats_pkg::IsqrtSeedCount,
  parameter logic [SeedCount*SeedW-1:0] SeedTable = wf_formats_pkg::IsqrtSeedTable,  // entry k at [SeedW*k +: SeedW]
  parameter int YW          = wf_formats_pkg::IsqrtYW,
  parameter int YF          = wf_formats_pkg::IsqrtYF,
  parameter int YQuant      = wf_formats_pkg::IsqrtYQuant,
  parameter int YOvf        = wf_formats_pkg::IsqrtYOvf,
  parameter int UnitW       = wf_formats_pkg::UnitW,
  parameter int UnitF       = wf_formats_pkg::UnitF,
  parameter int UnitQuant   = wf_formats_pkg::UnitQuant,
  parameter int UnitOvf     = wf_formats_pkg::UnitOvf,
  parameter int NewtonSteps = wf_formats_pkg::IsqrtNewtonSteps,
  parameter int MulW        = wf_formats_pkg::MulW
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      start_i,   // v_i held until done_o
  input  logic [N*VW-1:0]         v_i,       // element k at [VW*k +: VW]
  output logic [N*UnitW-1:0]      u_o,       // Unit raw, valid the cycle after done_o (zero if zero_o)
  output logic                      zero_o,    // the input was the zero vector
  output logic                      done_o,
  output logic signed [MulW-1:0]    mul_a_o,
  output logic signed [MulW-1:0]    mul_b_o,
  input  logic signed [2*MulW-1:0]  mul_p_i
);
  localparam int Steps   = 2 * N + 1 + 3 * NewtonSteps;
  localparam int StepW   = $clog2(Steps);
  localparam int CompW   = (N > 1) ? $clog2(N) : 1;
  localparam int XW      = 2 * VW + 2;           // sum of up to four squares
  localparam int PW      = $clog2(XW + 1);       // bit length of x
  localparam int SW      = PW;                   // s = ceil(p / 2) <= XW / 2 + 1
  localparam int NewtonFirst = N + 1;
  localparam int OutFirst    = N + 1 + 3 * NewtonSteps;
  localparam int ScW     = VW + UnitF + 2;       // v_i * 2^UnitF plus the rounding half

  logic [StepW-1:0] step;
  logic             busy;
  logic             last;
  wf_seq #(.Steps(Steps)) u_seq (
    .clk_i, .rst_ni, .start_i,
    .busy_o (busy),
    .step_o (step),
    .done_o (last)
  );

  logic        [XW-1:0]    x_q, x_d;
  logic        [SW-1:0]    s_q, s_d;
  logic        [MantW-1:0] mant_q, mant_d;
  logic signed [YW-1:0]    y_q, y_d, t_q, t_d;   // t: s' then h of the current Newton step
  logic        [N*UnitW-1:0] u_q, u_d;
  logic                    zero_q, zero_d;

  // Phase decode.
  logic               in_sq, in_shift, in_newton, in_out;
  logic [StepW-1:0]   nstep;     // step within the Newton phase
  logic [1:0]         nsub;      // 0: s' = m*y, 1: u = s'*y (and h), 2: y = y*h
  logic [StepW-1:0]   comp;      // component in the square / output phase
  assign in_sq     = (step < StepW'(N));
  assign in_shift  = (step == StepW'(N));
  assign in_newton = (step >= StepW'(NewtonFirst)) && (step < StepW'(OutFirst));
  assign in_out    = (step >= StepW'(OutFirst));
  assign nstep     = step - StepW'(NewtonFirst);
  assign nsub      = 2'(nstep % StepW'(3));
  assign comp      = in_out ? (step - StepW'(OutFirst)) : step;

  // Output-phase operand: v_comp / 2^s rounded half up, in Unit (never clips: |v_i| < 2^s).
  logic signed [VW-1:0]    v_sel;
  logic signed [ScW-1:0]   sc_wide, sc_shift;
  logic signed [UnitW-1:0] scaled;
  assign v_sel    = $signed(v_i[VW*comp[CompW-1:0] +: VW]);
  assign sc_wide  = (ScW'(v_sel) <<< UnitF) + ((ScW'(1) <<< s_q) >>> 1);
  assign sc_shift = sc_wide >>> s_q;
  assign scaled   = UnitW'(sc_shift);

  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_mul
    logic signed [MulW-1:0] mul_a_o_c;
    logic signed [MulW-1:0] mul_b_o_c;
    mul_a_o_c = MulW'(v_sel);
    mul_b_o_c = MulW'(v_sel);
    if (in_newton) begin
      case (nsub)
        2'd0:    begin mul_a_o_c = MulW'($signed({1'b0, mant_q})); mul_b_o_c = MulW'(y_q); end
        2'd1:    begin mul_a_o_c = MulW'(t_q); mul_b_o_c = MulW'(y_q); end
        default: begin mul_a_o_c = MulW'(y_q); mul_b_o_c = MulW'(t_q); end
      endcase
    end else if (in_out) begin
      mul_a_o_c = MulW'(scaled);
      mul_b_o_c = MulW'(y_q);
    end
    mul_a_o = mul_a_o_c;
    mul_b_o = mul_b_o_c;
  end

  // The Newton casts (IsqrtY) and the output cast (Unit).
  logic signed [YW-1:0] c_my, c_sy, c_yh, c_h;
  logic signed [UnitW-1:0] c_u;
  logic                 unused_ovf0, unused_ovf1, unused_ovf2, unused_ovf3, unused_ovf4;
  logic signed [YW+1:0] three_minus_u;
  wf_fx_resize #(.InW(2*MulW), .InF(MantW + YF), .OutW(YW), .OutF(YF), .Quant(YQuant), .Ovf(YOvf))
    u_cast_my (.in_i (mul_p_i), .out_o (c_my), .ovf_o (unused_ovf0));
  wf_fx_resize #(.InW(2*MulW), .InF(2 * YF), .OutW(YW), .OutF(YF), .Quant(YQuant), .Ovf(YOvf))
    u_cast_sy (.in_i (mul_p_i), .out_o (c_sy), .ovf_o (unused_ovf1));
  assign three_minus_u = ((YW + 2)'(3) <<< YF) - (YW + 2)'(c_sy);
  wf_fx_resize #(.InW(YW + 2), .InF(YF + 1), .OutW(YW), .OutF(YF), .Quant(YQuant), .Ovf(YOvf))
    u_cast_h (.in_i (three_minus_u), .out_o (c_h), .ovf_o (unused_ovf2));
  wf_fx_resize #(.InW(2*MulW), .InF(2 * YF), .OutW(YW), .OutF(YF), .Quant(YQuant), .Ovf(YOvf))
    u_cast_yh (.in_i (mul_p_i), .out_o (c_yh), .ovf_o (unused_ovf3));
  wf_fx_resize #(.InW(2*MulW), .InF(UnitF + YF), .OutW(UnitW), .OutF(UnitF), .Quant(UnitQuant), .Ovf(UnitOvf))
    u_cast_u (.in_i (mul_p_i), .out_o (c_u), .ovf_o (unused_ovf4));

  // Bit length of x, s = ceil(p / 2), the mantissa x / 4^s truncated to MantW bits, the seed.
  logic [PW-1:0]      p_len;
  logic [SW-1:0]      s_new;
  logic [XW+MantW-1:0] x_ext, x_al;
  logic [MantW-1:0]   mant_new;
  logic [SeedBits-1:0] top;
  logic [SeedBits-1:0] idx;
  // Bit length by binary search (PW halving steps instead of one test per bit of x): a simulator
  // evaluates this on every cycle, and the search is also the shallower circuit. A function, not an
  // always_comb that adds into its own result: no intermediate value reaches another process (Icarus 11
  // loops on those: docs/chip-pins.md, "Icarus").
  function automatic logic [PW-1:0] bit_len(input logic [XW-1:0] x);
    logic [PW-1:0] len;
    logic [XW-1:0] rest;
    len  = '0;
    rest = x;
    for (int lvl = PW - 1; lvl >= 0; lvl--) begin
      if ((rest >> (1 << lvl)) != '0) begin
        len  = len + PW'(1 << lvl);
        rest = rest >> (1 << lvl);
      end
    end
    bit_len = len + PW'(rest[0]);
  endfunction

  assign p_len    = bit_len(x_q);
  assign s_new    = SW'((p_len + PW'(1)) >> 1);
  // x / 4^s in IsqrtMant, rounded half up (exact when 2s <= MantW), saturated below 1.
  assign x_ext    = {x_q, MantW'(0)} + ((s_new == '0) ? '0 : ((XW + MantW)'(1) << (2 * s_new - 1)));
  assign x_al     = x_ext >> (2 * s_new);
  assign mant_new = (x_al[XW+MantW-1:MantW] != '0) ? '1 : x_al[MantW-1:0];
  assign top      = mant_new[MantW-1 -: SeedBits];
  assign idx      = top - SeedBits'(SeedFirst);

  logic [SeedW-1:0] seed;
  assign seed = (32'(idx) < SeedCount) ? SeedTable[SeedW * idx +: SeedW] : '0;  // zero input only

  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_next
    logic [XW-1:0] x_d_c;
    logic [SW-1:0] s_d_c;
    logic [MantW-1:0] mant_d_c;
    logic signed [YW-1:0] y_d_c;
    logic signed [YW-1:0] t_d_c;
    logic [N*UnitW-1:0] u_d_c;
    logic zero_d_c;
    x_d_c    = x_q;
    s_d_c    = s_q;
    mant_d_c = mant_q;
    y_d_c    = y_q;
    t_d_c    = t_q;
    u_d_c    = u_q;
    zero_d_c = zero_q;
    if (start_i && !busy) begin
      x_d_c = '0;
    end
    if (busy) begin
      if (in_sq) begin
        x_d_c = x_q + XW'($unsigned(mul_p_i));
      end else if (in_shift) begin
        s_d_c    = s_new;
        mant_d_c = mant_new;
        y_d_c    = YW'(seed) <<< (YF - SeedF);
        zero_d_c = (x_q == '0);
      end else if (in_newton) begin
        case (nsub)
          2'd0:    t_d_c = c_my;
          2'd1:    t_d_c = c_h;
          default: y_d_c = c_yh;
        endcase
      end else if (in_out) begin
        u_d_c[UnitW*comp[CompW-1:0] +: UnitW] = zero_q ? '0 : c_u;
      end
    end
    x_d    = x_d_c;
    s_d    = s_d_c;
    mant_d = mant_d_c;
    y_d    = y_d_c;
    t_d    = t_d_c;
    u_d    = u_d_c;
    zero_d = zero_d_c;
  end

  wf_dff #(.W(1)) u_state (
    .clk_i, .rst_ni,
    .d_i (zero_d),
    .q_o (zero_q)
  );
  // The sum of squares is cleared at the start, the shift, mantissa, Newton values and the unit vector
  // are written in every run before they are read: no reset value needed (docs/rtl.md, "Flops without
  // reset"). The 32-bit-multiple fields first (lowest bits), so each stays word-aligned in a simulator's
  // copy of the vector (docs/rtl.md, "Co-simulation speed").
  wf_dff_nr #(.W(XW + SW + MantW + 2 * YW + N * UnitW)) u_data (
    .clk_i,
    .d_i ({s_d, mant_d, x_d, y_d, t_d, u_d}),
    .q_o ({s_q, mant_q, x_q, y_q, t_q, u_q})
  );

  // Bits that are provably sign copies (|v_i| / 2^s <= 1) or zero (comp < N).
  logic unused_bits;
  assign unused_bits = ^{sc_shift[ScW-1:UnitW], comp};

  assign u_o    = u_q;
  assign zero_o = zero_q;
  assign done_o = last;
endmodule
