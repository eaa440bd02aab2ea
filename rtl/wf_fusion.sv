// wf_fusion: complementary fusion (MagnetOFuse). Operation sequence of
// model/datapath/fusion.cpp (docs/model.md, "fusion"):
//   1. fix valid: dir = normalize(fix_moment) (zero moment: ZeroNorm, direction kept)
//   2. D_i = Pos(D_mx * dir_i);  pred_i = Pos(P_i + D_i)          dir = heading or the latched direction
//   3. alpha = min(Alpha(alpha_min + Alpha(slope * |D_mx|)), alpha_max)
//   4. mode 1 or 2, fix, no fix yet: P = P_mag (alpha reported 1); mode 1, fix: innov_i = Innov(P_mag_i - pred_i),
//      P_i = Pos(pred_i * 2^(ProdF - PosF) + alpha * innov_i) (alpha reported); otherwise P = pred (alpha 0)
// Iterative on the shared multiplier: normalization (16 cycles, only with a fix), one latch cycle, then 7 cycles.
module wf_fusion #(
  parameter int DmxW       = wf_formats_pkg::DmxW,
  parameter int DmxF       = wf_formats_pkg::DmxF,
  parameter int UnitW      = wf_formats_pkg::UnitW,
  parameter int UnitF      = wf_formats_pkg::UnitF,
  parameter int PosW       = wf_formats_pkg::PosW,
  parameter int PosF       = wf_formats_pkg::PosF,
  parameter int PosQuant   = wf_formats_pkg::PosQuant,
  parameter int PosOvf     = wf_formats_pkg::PosOvf,
  parameter int FixW       = wf_formats_pkg::FixPosW,
  parameter int FixF       = wf_formats_pkg::FixPosF,
  parameter int MomW       = wf_formats_pkg::FixMomentW,
  parameter int AlphaW     = wf_formats_pkg::AlphaW,
  parameter int AlphaF     = wf_formats_pkg::AlphaF,
  parameter int AlphaQuant = wf_formats_pkg::AlphaQuant,
  parameter int AlphaOvf   = wf_formats_pkg::AlphaOvf,
  parameter int SlopeW     = wf_formats_pkg::AlphaSlopeW,
  parameter int SlopeF     = wf_formats_pkg::AlphaSlopeF,
  parameter int InnovW     = wf_formats_pkg::InnovW,
  parameter int InnovF     = wf_formats_pkg::InnovF,
  parameter int InnovQuant = wf_formats_pkg::InnovQuant,
  parameter int InnovOvf   = wf_formats_pkg::InnovOvf,
  parameter int UnitQuant  = wf_formats_pkg::UnitQuant,
  parameter int UnitOvf    = wf_formats_pkg::UnitOvf,
  parameter int MulW       = wf_formats_pkg::MulW
) (
  input  logic                          clk_i,
  input  logic                          rst_ni,
  input  logic                          init_i,        // state reset: P = start, no direction, no fix
  input  logic                          start_i,       // inputs held until done_o
  input  logic signed [DmxW-1:0]        d_mx_i,
  input  logic        [3*UnitW-1:0]     heading_i,     // x, y, z; element k at [W*k +: W]
  input  logic                          fix_valid_i,
  input  logic        [3*FixW-1:0]      fix_pos_i,
  input  logic        [3*MomW-1:0]      fix_mom_i,
  input  logic                          dir_source_i,  // 0 AHRS heading, 1 host moment
  input  logic        [1:0]             fuse_mode_i,   // 0 odometry, 1 fuse every fix, 2 first fix only
  input  logic signed [AlphaW-1:0]      alpha_min_i,
  input  logic signed [AlphaW-1:0]      alpha_max_i,
  input  logic signed [SlopeW-1:0]      alpha_slope_i,
  input  logic        [3*FixW-1:0]      start_pos_i,
  output logic        [3*PosW-1:0]      pos_o,         // valid the cycle after done_o
  output logic signed [AlphaW-1:0]      alpha_o,
  output logic                          fix_used_o,
  output logic                          have_dir_o,
  output logic                          sat_o,         // a cast clipped during the last pass
  output logic                          zero_o,        // the last pass saw a zero host moment
  output logic                          done_o,
  output logic signed [MulW-1:0]        mul_a_o,
  output logic signed [MulW-1:0]        mul_b_o,
  input  logic signed [2*MulW-1:0]      mul_p_i
);
  localparam int Steps    = 7;
  localparam int FixShift = PosF - FixF;        // FixPos -> Pos is an exact left shift
  localparam int ProdF    = AlphaF + InnovF;
  localparam int PredShift = ProdF - PosF;
  localparam int AccW     = 2 * MulW + 4;
  localparam int MagW     = DmxW + 1;

  localparam int StateW = 2;
  typedef enum logic [StateW-1:0] {StIdle, StNorm, StLatch, StSeq} state_e;
  state_e state_q, state_d;

  // Normalization of the host moment on the shared multiplier.
  logic                          norm_start, norm_done, norm_zero;
  logic        [3*UnitW-1:0]     norm_u;
  logic signed [MulW-1:0]        norm_a, norm_b;
  // The isqrt formats (mantissa, seed table, Newton steps) are wf_normalize's own package defaults.
  wf_normalize #(
    .N(3), .VW(MomW), .UnitW(UnitW), .UnitF(UnitF), .UnitQuant(UnitQuant), .UnitOvf(UnitOvf), .MulW(MulW)
  ) u_norm (
    .clk_i, .rst_ni,
    .start_i (norm_start),
    .v_i     (fix_mom_i),
    .u_o     (norm_u),
    .zero_o  (norm_zero),
    .done_o  (norm_done),
    .mul_a_o (norm_a),
    .mul_b_o (norm_b),
    .mul_p_i
  );

  logic       seq_start, seq_busy, seq_last;
  logic [2:0] step;
  wf_seq #(.Steps(Steps)) u_seq (
    .clk_i, .rst_ni,
    .start_i (seq_start),
    .busy_o  (seq_busy),
    .step_o  (step),
    .done_o  (seq_last)
  );

  logic        [3*PosW-1:0]     pos_q, pos_d, pred_q, pred_d;
  logic        [3*UnitW-1:0]    dir_q, dir_d;
  logic                         have_dir_q, have_dir_d, have_fix_q, have_fix_d;
  logic signed [AlphaW-1:0]     alpha_q, alpha_d;
  logic                         sat_q, sat_d, zero_q, zero_d, used_q, used_d, first_q, first_d;

  // Direction of travel and the component of this step.
  logic [1:0] comp;
  assign comp = (step < 3'd3) ? 2'(step) : 2'(step - 3'd4);
  logic signed [UnitW-1:0] dir_sel;
  assign dir_sel = !dir_source_i ? $signed(heading_i[UnitW*comp +: UnitW]) :
                   (have_dir_q ? $signed(dir_q[UnitW*comp +: UnitW]) : '0);

  logic signed [MagW-1:0] mag;
  assign mag = d_mx_i[DmxW-1] ? -(MagW'(d_mx_i)) : MagW'(d_mx_i);

  // Innovation of the current component against the fix.
  logic signed [PosW+1:0]   p_mag, innov_wide;
  logic signed [InnovW-1:0] innov;
  logic                     innov_ovf;
  assign p_mag      = (PosW + 2)'($signed(fix_pos_i[FixW*comp +: FixW])) <<< FixShift;
  assign innov_wide = p_mag - (PosW + 2)'($signed(pred_q[PosW*comp +: PosW]));
  wf_fx_resize #(.InW(PosW + 2), .InF(PosF), .OutW(InnovW), .OutF(InnovF), .Quant(InnovQuant), .Ovf(InnovOvf))
    u_cast_innov (.in_i (innov_wide), .out_o (innov), .ovf_o (innov_ovf));

  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_mul
    logic signed [MulW-1:0] mul_a_o_c;
    logic signed [MulW-1:0] mul_b_o_c;
    mul_a_o_c = MulW'(d_mx_i);
    mul_b_o_c = MulW'(dir_sel);
    if (state_q == StNorm) begin
      mul_a_o_c = norm_a;
      mul_b_o_c = norm_b;
    end else if (step == 3'd3) begin
      mul_a_o_c = MulW'(alpha_slope_i);
      mul_b_o_c = MulW'(mag);
    end else if (step >= 3'd4) begin
      mul_a_o_c = MulW'(alpha_q);
      mul_b_o_c = MulW'(innov);
    end
    mul_a_o = mul_a_o_c;
    mul_b_o = mul_b_o_c;
  end

  // Step 0..2: D_i and pred_i.
  logic signed [PosW-1:0] d_cast, pred_cast;
  logic                   d_ovf, pred_ovf;
  logic signed [PosW+1:0] pred_wide;
  wf_fx_resize #(.InW(2*MulW), .InF(DmxF + UnitF), .OutW(PosW), .OutF(PosF), .Quant(PosQuant), .Ovf(PosOvf))
    u_cast_d (.in_i (mul_p_i), .out_o (d_cast), .ovf_o (d_ovf));
  assign pred_wide = (PosW + 2)'($signed(pos_q[PosW*comp +: PosW])) + (PosW + 2)'(d_cast);
  wf_fx_resize #(.InW(PosW + 2), .InF(PosF), .OutW(PosW), .OutF(PosF), .Quant(PosQuant), .Ovf(PosOvf))
    u_cast_pred (.in_i (pred_wide), .out_o (pred_cast), .ovf_o (pred_ovf));

  // Step 3: alpha.
  logic signed [AlphaW-1:0] ramp, alpha_sum;
  logic                     ramp_ovf, alpha_ovf;
  logic signed [AlphaW+1:0] alpha_wide;
  wf_fx_resize #(.InW(2*MulW), .InF(SlopeF + DmxF), .OutW(AlphaW), .OutF(AlphaF), .Quant(AlphaQuant), .Ovf(AlphaOvf))
    u_cast_ramp (.in_i (mul_p_i), .out_o (ramp), .ovf_o (ramp_ovf));
  assign alpha_wide = (AlphaW + 2)'(alpha_min_i) + (AlphaW + 2)'(ramp);
  wf_fx_resize #(.InW(AlphaW + 2), .InF(AlphaF), .OutW(AlphaW), .OutF(AlphaF), .Quant(AlphaQuant), .Ovf(AlphaOvf))
    u_cast_alpha (.in_i (alpha_wide), .out_o (alpha_sum), .ovf_o (alpha_ovf));

  // Step 4..6: fused position.
  logic signed [AccW-1:0] fuse_wide;
  logic signed [PosW-1:0] fuse_cast;
  logic                   fuse_ovf;
  assign fuse_wide = (AccW'($signed(pred_q[PosW*comp +: PosW])) <<< PredShift) + AccW'(mul_p_i);
  wf_fx_resize #(.InW(AccW), .InF(ProdF), .OutW(PosW), .OutF(PosF), .Quant(PosQuant), .Ovf(PosOvf))
    u_cast_fuse (.in_i (fuse_wide), .out_o (fuse_cast), .ovf_o (fuse_ovf));

  // Mode 1 or 2 take the first fix as the position; mode 1 then fuses every fix (model fusion.cpp).
  logic take_first, fusing;
  assign take_first = (fuse_mode_i != 2'd0) && fix_valid_i && !have_fix_q;
  assign fusing     = (fuse_mode_i == 2'd1) && fix_valid_i && have_fix_q;

  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_state
    state_e state_d_c;
    logic [3*PosW-1:0] pos_d_c;
    logic [3*PosW-1:0] pred_d_c;
    logic [3*UnitW-1:0] dir_d_c;
    logic have_dir_d_c;
    logic have_fix_d_c;
    logic signed [AlphaW-1:0] alpha_d_c;
    logic sat_d_c;
    logic zero_d_c;
    logic used_d_c;
    logic first_d_c;
    logic norm_start_c;
    logic seq_start_c;
    state_d_c       = state_q;
    pos_d_c         = pos_q;
    pred_d_c        = pred_q;
    dir_d_c         = dir_q;
    have_dir_d_c    = have_dir_q;
    have_fix_d_c    = have_fix_q;
    alpha_d_c       = alpha_q;
    sat_d_c         = sat_q;
    zero_d_c        = zero_q;
    used_d_c        = used_q;
    first_d_c       = first_q;
    norm_start_c    = 1'b0;
    seq_start_c     = 1'b0;
    case (state_q)
      StIdle: begin
        if (start_i) begin
          sat_d_c  = 1'b0;
          zero_d_c = 1'b0;
          used_d_c = 1'b0;
          if (fix_valid_i) begin
            norm_start_c = 1'b1;
            state_d_c    = StNorm;
          end else begin
            seq_start_c = 1'b1;
            state_d_c   = StSeq;
          end
        end
      end
      StNorm: begin
        if (norm_done) begin
          state_d_c = StLatch;
        end
      end
      StLatch: begin
        // The normalization result is registered: latch it, then run the sequence.
        if (norm_zero) begin
          zero_d_c = 1'b1;
        end else begin
          dir_d_c      = norm_u;
          have_dir_d_c = 1'b1;
        end
        seq_start_c = 1'b1;
        state_d_c   = StSeq;
      end
      StSeq: begin
        if (seq_busy) begin
          if (step < 3'd3) begin
            pred_d_c[PosW*comp +: PosW] = pred_cast;
            sat_d_c        = sat_d_c | d_ovf | pred_ovf;
          end else if (step == 3'd3) begin
            alpha_d_c = (alpha_sum > alpha_max_i) ? alpha_max_i : alpha_sum;  // alpha of this sample
            sat_d_c   = sat_d_c | ramp_ovf | alpha_ovf;
          end else if (take_first) begin
            pos_d_c[PosW*comp +: PosW] = PosW'(p_mag);
          end else if (fusing) begin
            pos_d_c[PosW*comp +: PosW] = fuse_cast;
            sat_d_c       = sat_d_c | innov_ovf | fuse_ovf;
          end else begin
            pos_d_c[PosW*comp +: PosW] = pred_q[PosW*comp +: PosW];
          end
        end
        if (seq_last) begin
          used_d_c  = take_first | fusing;
          first_d_c = take_first;
          if (take_first) begin
            have_fix_d_c = 1'b1;
          end
          state_d_c = StIdle;
        end
      end
      default: state_d_c = StIdle;
    endcase
    if (init_i) begin
      for (int i = 0; i < 3; i++) begin
        pos_d_c[PosW*i +: PosW] = PosW'($signed(start_pos_i[FixW*i +: FixW])) <<< FixShift;
      end
      dir_d_c      = '0;
      have_dir_d_c = 1'b0;
      have_fix_d_c = 1'b0;
    end
    state_d    = state_d_c;
    pos_d      = pos_d_c;
    pred_d     = pred_d_c;
    dir_d      = dir_d_c;
    have_dir_d = have_dir_d_c;
    have_fix_d = have_fix_d_c;
    alpha_d    = alpha_d_c;
    sat_d      = sat_d_c;
    zero_d     = zero_d_c;
    used_d     = used_d_c;
    first_d    = first_d_c;
    norm_start = norm_start_c;
    seq_start  = seq_start_c;
  end

  // The control state and its six one-bit flags, reset to idle with nothing latched, taken or fused.
  localparam int NumFlags = 6;
  wf_dff #(.W(StateW + NumFlags)) u_ctrl (
    .clk_i, .rst_ni,
    .d_i ({state_d, have_dir_d, have_fix_d, sat_d, zero_d, used_d, first_d}),
    .q_o ({state_q, have_dir_q, have_fix_q, sat_q, zero_q, used_q, first_q})
  );

  // The prediction and alpha are written in every run before they are read; the position and the
  // direction are set by init_i, which wf_top raises in the first cycle after every reset, and the
  // direction is read only with have_dir_q (docs/rtl.md, "Flops without reset").
  wf_dff_nr #(.W(2 * 3 * PosW + 3 * UnitW + AlphaW)) u_data (
    .clk_i,
    .d_i ({pos_d, pred_d, dir_d, alpha_d}),
    .q_o ({pos_q, pred_q, dir_q, alpha_q})
  );

  assign pos_o      = pos_q;
  // Reported alpha: 1 at the first fix, the fused alpha, or 0 when nothing was fused.
  assign alpha_o    = !used_q ? '0 : (first_q ? AlphaW'(1) <<< AlphaF : alpha_q);
  assign fix_used_o = used_q;
  assign have_dir_o = have_dir_q;
  assign sat_o      = sat_q;
  assign zero_o     = zero_q;
  assign done_o     = seq_last;
endmodule
