// wf_ahrs: the hardware AHRS (docs/method1.md): quaternion complementary filter with cross-product feedback of
// the gravity and magnetic-west residuals (x-io Fusion's revised Madgwick filter), start-up gain ramp,
// acceleration / magnetic rejection with recovery, restart on gyroscope over-range. Operation sequence
// of model/datapath/ahrs.cpp (docs/model.md, "ahrs"), product for product:
//   start cycle : over-range restart, gain ramp (GainDt cast)
//   micro-program (ROM below, one product per cycle on the shared multiplier, exact accumulation, one
//   cast per result): half gravity; accelerometer feedback (normalize, cross, dot, optional normalize,
//   |fb|^2, rejection); half west, gravity x mag, the same feedback for GM (one subroutine, two passes);
//   half angle; q + q (x) th; normalize q. Jumps and normalization starts are taken by the operation
//   before them, so no cycle only waits (docs/rtl.md, "Block diagram").
// Normalizations use one wf_normalize (N = 4; a 3-vector has a zero fourth component, which gives the
// model's normalize<3> result exactly). The micro-program is generated (see docs/rtl.md).
module wf_ahrs #(
  parameter int CalW        = wf_formats_pkg::ImuCalW,
  parameter int CalF        = wf_formats_pkg::ImuCalF,
  parameter int MagW        = wf_formats_pkg::MagCalW,
  parameter int MagF        = wf_formats_pkg::MagCalF,
  parameter int UnitW       = wf_formats_pkg::UnitW,
  parameter int UnitF       = wf_formats_pkg::UnitF,
  parameter int UnitQuant   = wf_formats_pkg::UnitQuant,
  parameter int UnitOvf     = wf_formats_pkg::UnitOvf,
  parameter int GmW         = wf_formats_pkg::CrossGMW,
  parameter int GmF         = wf_formats_pkg::CrossGMF,
  parameter int GmQuant     = wf_formats_pkg::CrossGMQuant,
  parameter int GmOvf       = wf_formats_pkg::CrossGMOvf,
  parameter int ThW         = wf_formats_pkg::HalfAngleW,
  parameter int ThF         = wf_formats_pkg::HalfAngleF,
  parameter int ThQuant     = wf_formats_pkg::HalfAngleQuant,
  parameter int ThOvf       = wf_formats_pkg::HalfAngleOvf,
  parameter int QuatW       = wf_formats_pkg::QuatW,
  parameter int QuatF       = wf_formats_pkg::QuatF,
  parameter int QuatQuant   = wf_formats_pkg::QuatQuant,
  parameter int QuatOvf     = wf_formats_pkg::QuatOvf,
  parameter int GainW       = wf_formats_pkg::GainDtW,
  parameter int GainF       = wf_formats_pkg::GainDtF,
  parameter int GainQuant   = wf_formats_pkg::GainDtQuant,
  parameter int GainOvf     = wf_formats_pkg::GainDtOvf,
  parameter int ThrW        = wf_formats_pkg::ThresholdW,
  parameter int ThrF        = wf_formats_pkg::ThresholdF,
  parameter int GScaleW     = wf_formats_pkg::GyroScaleW,
  parameter int GScaleF     = wf_formats_pkg::GyroScaleF,
  parameter int PeriodW     = wf_formats_pkg::Count16W,
  parameter int MulW        = wf_formats_pkg::MulW
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic                        init_i,      // state reset: identity, start-up ramp (x-io reset)
  input  logic                        start_i,     // inputs held until done_o
  input  logic        [3*CalW-1:0]   gyro_i,      // x, y, z; element k at [W*k +: W]
  input  logic        [3*CalW-1:0]   acc_i,
  input  logic        [3*MagW-1:0]   mag_i,
  input  logic        [3*GScaleW-1:0] gyro_scale_i,  // per IMU axis x, y, z (GyroScale raw)
  input  logic signed [CalW-1:0]      gyro_range_i,
  input  logic signed [GainW-1:0]     gain_i,
  input  logic signed [GainW-1:0]     gain_init_i,
  input  logic signed [GainW-1:0]     gain_step_i,
  input  logic signed [ThrW-1:0]      acc_reject_i,
  input  logic signed [ThrW-1:0]      mag_reject_i,
  input  logic        [PeriodW-1:0]   period_i,
  output logic        [4*QuatW-1:0]  q_o,         // w, x, y, z, valid the cycle after done_o
  output logic        [5:0]           flags_o,     // live flags, status.def bits 0..5
  output logic                        sat_o,       // a cast clipped during the last pass
  output logic                        zero_o,      // a zero vector met a normalization
  output logic                        restart_o,   // gyroscope over-range restart this pass
  output logic                        done_o,
  output logic signed [MulW-1:0]      mul_a_o,
  output logic signed [MulW-1:0]      mul_b_o,
  input  logic signed [2*MulW-1:0]    mul_p_i
);
  localparam int RW      = MulW;                   // operand width (the multiplier's)
  // Stored width of an operand register: every value written is one of the four casts below or a unit
  // vector, so the register keeps that many bits and is sign-extended to RW when read (at least 32: the
  // normalization reads 32 bits of C, GM and QU).
  localparam int UgW     = (UnitW > GmW) ? UnitW : GmW;
  localparam int TqW     = (ThW > QuatW) ? ThW : QuatW;
  localparam int SW      = (UgW > TqW) ? UgW : TqW;
  localparam int AccW    = 2 * MulW + 8;           // exact sum of four products and the shifted gyro term
  localparam int PF      = 2 * UnitF;              // products of two Unit / Quat values
  localparam int ShlAmt  = PF - (CalF + GScaleF);  // gyro * scale aligned to PF
  localparam int QuF     = QuatF + ThF;            // q (x) theta
  localparam int GmSrcF  = UnitF + MagF;           // half gravity x magnetometer
  localparam int ThrShift = PF - ThrF;
  localparam int TrigW   = PeriodW + 3;            // trigger counter, may dip to -9 before the clamp
  localparam int PcW     = 7;

  // Live flag bits (status.def order).
  localparam int FlInit = 0, FlAccIgn = 1, FlMagIgn = 2, FlAccRec = 3, FlMagRec = 4, FlRateRec = 5;

  // Operands: 0..31 are registers, the rest are inputs, settings and constants. Registers whose values
  // are never live at the same time share an entry (each run of the micro-program below): GM with C (GM
  // is read only by the normalization at pc 35, C is next written at pc 38 and last read at pc 21), TH
  // with HG (HG is last read at pc 34, TH written from pc 53), QU with HM and V0 (both last read at pc
  // 45, QU written from pc 61). Vectors stay consecutive entries (the normalization reads them so).
  localparam int NumR = 22;   // entries in use: 0 .. NumR-1
  localparam logic [5:0] OQ0     = 6'd0;
  localparam logic [5:0] OQ1     = 6'd1;
  localparam logic [5:0] OQ2     = 6'd2;
  localparam logic [5:0] OQ3     = 6'd3;
  localparam logic [5:0] OHG0    = 6'd4;
  localparam logic [5:0] OHG1    = 6'd5;
  localparam logic [5:0] OHG2    = 6'd6;
  localparam logic [5:0] OHM0    = 6'd7;
  localparam logic [5:0] OHM1    = 6'd8;
  localparam logic [5:0] OHM2    = 6'd9;
  localparam logic [5:0] OV0     = 6'd10;
  localparam logic [5:0] OV1     = 6'd11;
  localparam logic [5:0] OV2     = 6'd12;
  localparam logic [5:0] OC0     = 6'd13;
  localparam logic [5:0] OC1     = 6'd14;
  localparam logic [5:0] OC2     = 6'd15;
  localparam logic [5:0] OFA0    = 6'd16;
  localparam logic [5:0] OFA1    = 6'd17;
  localparam logic [5:0] OFA2    = 6'd18;
  localparam logic [5:0] OFM0    = 6'd19;
  localparam logic [5:0] OFM1    = 6'd20;
  localparam logic [5:0] OFM2    = 6'd21;
  localparam logic [5:0] OGM0    = OC0;
  localparam logic [5:0] OGM1    = OC1;
  localparam logic [5:0] OGM2    = OC2;
  localparam logic [5:0] OTH0    = OHG0;
  localparam logic [5:0] OTH1    = OHG1;
  localparam logic [5:0] OTH2    = OHG2;
  localparam logic [5:0] OQU0    = OHM0;
  localparam logic [5:0] OQU1    = OHM1;
  localparam logic [5:0] OQU2    = OHM2;
  localparam logic [5:0] OQU3    = OV0;
  localparam logic [5:0] OGYRO0  = 6'd32;
  localparam logic [5:0] OGYRO1  = 6'd33;
  localparam logic [5:0] OGYRO2  = 6'd34;
  localparam logic [5:0] OMAG0   = 6'd35;
  localparam logic [5:0] OMAG1   = 6'd36;
  localparam logic [5:0] OMAG2   = 6'd37;
  localparam logic [5:0] OGSCALE0 = 6'd38;
  localparam logic [5:0] OGSCALE1 = 6'd39;
  localparam logic [5:0] OGSCALE2 = 6'd40;
  localparam logic [5:0] OGAIN   = 6'd41;
  localparam logic [5:0] OFSUM0  = 6'd42;
  localparam logic [5:0] OFSUM1  = 6'd43;
  localparam logic [5:0] OFSUM2  = 6'd44;
  localparam logic [5:0] OK2P31  = 6'd45;

  typedef enum logic [2:0] {OpMac, OpJmpIf, OpNorm, OpAccept, OpEnd} op_e;
  typedef enum logic [2:0] {CondAccZero, CondMagZero, CondDotNonNeg, CondNormZero, CondRet} cond_e;
  typedef enum logic [1:0] {SrcMeas, SrcC, SrcQu} src_e;
  typedef enum logic [1:0] {DstV, DstC, DstQ} dst_e;
  typedef enum logic [2:0] {CtRaw, CtUnit, CtGm, CtTh, CtQuat} ct_e;
  // The encodings of the design that had a separate start state (3'd1): with the 2-bit encoding,
  // the mapped StRun decode that selects every operand register's write became the chip's critical
  // path in the sign-off (15.1 against 21.6 MHz; docs/rtl.md, "Co-simulation speed").
  typedef enum logic [2:0] {StIdle = 3'd0, StRun = 3'd2, StNormWait = 3'd3, StNormWr = 3'd4} state_e;

  // ---- micro-program ROM ---------------------------------------------------------------------
  logic [PcW-1:0] pc_q, pc_d;
  op_e            op;
  logic [5:0]     a_sel, b_sel;
  logic [4:0]     a_dst;           // destinations are registers 0..31
  logic           neg, first, init_half, shl, wr;
  logic           jmp;             // a MAC or accept step that also jumps to target when cond holds
  logic           nrm;             // this step also starts the normalization of the next entry (unless it jumps)
  logic           bh;              // b is the pass's half vector: HG, or HM in the magnetometer pass
  logic           call;            // this step starts the magnetometer pass of the feedback at target
  ct_e            ct;
  cond_e          cond;
  src_e           src;
  dst_e           dst;
  logic [PcW-1:0] target;

  always_comb begin
    op        = OpEnd;
    a_sel     = OQ0;
    b_sel     = OQ0;
    a_dst     = 5'(OQ0);
    neg       = 1'b0;
    first     = 1'b0;
    init_half = 1'b0;
    shl       = 1'b0;
    wr        = 1'b0;
    jmp       = 1'b0;
    nrm       = 1'b0;
    bh        = 1'b0;
    call      = 1'b0;
    ct        = CtRaw;
    cond      = CondAccZero;
    src       = SrcMeas;
    dst       = DstV;
    target    = '0;
    case (pc_q)
      PcW'(0): begin op = OpMac; a_sel = OQ1; b_sel = OQ3; first = 1'b1; end
      PcW'(1): begin op = OpMac; a_sel = OQ0; b_sel = OQ2; neg = 1'b1; wr = 1'b1; a_dst = 5'(OHG0); ct = CtUnit; end
      PcW'(2): begin op = OpMac; a_sel = OQ2; b_sel = OQ3; first = 1'b1; end
      PcW'(3): begin op = OpMac; a_sel = OQ0; b_sel = OQ1; wr = 1'b1; a_dst = 5'(OHG1); ct = CtUnit; end
      PcW'(4): begin op = OpMac; a_sel = OQ0; b_sel = OQ0; first = 1'b1; init_half = 1'b1; end
      PcW'(5): begin op = OpMac; a_sel = OQ3; b_sel = OQ3; wr = 1'b1; a_dst = 5'(OHG2); ct = CtUnit; nrm = 1'b1; jmp = 1'b1; cond = CondAccZero; target = PcW'(21); end
      PcW'(6): begin op = OpNorm; src = SrcMeas; dst = DstV; jmp = 1'b1; cond = CondNormZero; target = PcW'(34); end
      PcW'(7): begin op = OpMac; a_sel = OV1; b_sel = OHG2; first = 1'b1; bh = 1'b1; end
      PcW'(8): begin op = OpMac; a_sel = OV2; b_sel = OHG1; neg = 1'b1; bh = 1'b1; wr = 1'b1; a_dst = 5'(OC0); ct = CtUnit; end
      PcW'(9): begin op = OpMac; a_sel = OV2; b_sel = OHG0; first = 1'b1; bh = 1'b1; end
      PcW'(10): begin op = OpMac; a_sel = OV0; b_sel = OHG2; neg = 1'b1; bh = 1'b1; wr = 1'b1; a_dst = 5'(OC1); ct = CtUnit; end
      PcW'(11): begin op = OpMac; a_sel = OV0; b_sel = OHG1; first = 1'b1; bh = 1'b1; end
      PcW'(12): begin op = OpMac; a_sel = OV1; b_sel = OHG0; neg = 1'b1; bh = 1'b1; wr = 1'b1; a_dst = 5'(OC2); ct = CtUnit; end
      PcW'(13): begin op = OpMac; a_sel = OV0; b_sel = OHG0; first = 1'b1; bh = 1'b1; end
      PcW'(14): begin op = OpMac; a_sel = OV1; b_sel = OHG1; bh = 1'b1; end
      PcW'(15): begin op = OpMac; a_sel = OV2; b_sel = OHG2; bh = 1'b1; nrm = 1'b1; jmp = 1'b1; cond = CondDotNonNeg; target = PcW'(17); end
      PcW'(16): begin op = OpNorm; src = SrcC; dst = DstC; end
      PcW'(17): begin op = OpMac; a_sel = OC0; b_sel = OC0; first = 1'b1; end
      PcW'(18): begin op = OpMac; a_sel = OC1; b_sel = OC1; end
      PcW'(19): begin op = OpMac; a_sel = OC2; b_sel = OC2; end
      PcW'(20): begin op = OpAccept; jmp = 1'b1; cond = CondRet; target = PcW'(34); end
      PcW'(21): begin op = OpJmpIf; cond = CondMagZero; target = PcW'(34); end
      PcW'(22): begin op = OpMac; a_sel = OQ1; b_sel = OQ2; first = 1'b1; end
      PcW'(23): begin op = OpMac; a_sel = OQ0; b_sel = OQ3; wr = 1'b1; a_dst = 5'(OHM0); ct = CtUnit; end
      PcW'(24): begin op = OpMac; a_sel = OQ0; b_sel = OQ0; first = 1'b1; init_half = 1'b1; end
      PcW'(25): begin op = OpMac; a_sel = OQ2; b_sel = OQ2; wr = 1'b1; a_dst = 5'(OHM1); ct = CtUnit; end
      PcW'(26): begin op = OpMac; a_sel = OQ2; b_sel = OQ3; first = 1'b1; end
      PcW'(27): begin op = OpMac; a_sel = OQ0; b_sel = OQ1; neg = 1'b1; wr = 1'b1; a_dst = 5'(OHM2); ct = CtUnit; end
      PcW'(28): begin op = OpMac; a_sel = OHG1; b_sel = OMAG2; first = 1'b1; end
      PcW'(29): begin op = OpMac; a_sel = OHG2; b_sel = OMAG1; neg = 1'b1; wr = 1'b1; a_dst = 5'(OGM0); ct = CtGm; end
      PcW'(30): begin op = OpMac; a_sel = OHG2; b_sel = OMAG0; first = 1'b1; end
      PcW'(31): begin op = OpMac; a_sel = OHG0; b_sel = OMAG2; neg = 1'b1; wr = 1'b1; a_dst = 5'(OGM1); ct = CtGm; end
      PcW'(32): begin op = OpMac; a_sel = OHG0; b_sel = OMAG1; first = 1'b1; end
      PcW'(33): begin op = OpMac; a_sel = OHG1; b_sel = OMAG0; neg = 1'b1; wr = 1'b1; a_dst = 5'(OGM2); ct = CtGm; call = 1'b1; target = PcW'(6); end
      PcW'(34): begin op = OpMac; a_sel = OGYRO0; b_sel = OGSCALE0; first = 1'b1; shl = 1'b1; end
      PcW'(35): begin op = OpMac; a_sel = OFSUM0; b_sel = OGAIN; wr = 1'b1; a_dst = 5'(OTH0); ct = CtTh; end
      PcW'(36): begin op = OpMac; a_sel = OGYRO1; b_sel = OGSCALE1; first = 1'b1; shl = 1'b1; end
      PcW'(37): begin op = OpMac; a_sel = OFSUM1; b_sel = OGAIN; wr = 1'b1; a_dst = 5'(OTH1); ct = CtTh; end
      PcW'(38): begin op = OpMac; a_sel = OGYRO2; b_sel = OGSCALE2; first = 1'b1; shl = 1'b1; end
      PcW'(39): begin op = OpMac; a_sel = OFSUM2; b_sel = OGAIN; wr = 1'b1; a_dst = 5'(OTH2); ct = CtTh; end
      PcW'(40): begin op = OpMac; a_sel = OQ0; b_sel = OK2P31; first = 1'b1; end
      PcW'(41): begin op = OpMac; a_sel = OQ1; b_sel = OTH0; neg = 1'b1; end
      PcW'(42): begin op = OpMac; a_sel = OQ2; b_sel = OTH1; neg = 1'b1; end
      PcW'(43): begin op = OpMac; a_sel = OQ3; b_sel = OTH2; neg = 1'b1; wr = 1'b1; a_dst = 5'(OQU0); ct = CtQuat; end
      PcW'(44): begin op = OpMac; a_sel = OQ1; b_sel = OK2P31; first = 1'b1; end
      PcW'(45): begin op = OpMac; a_sel = OQ0; b_sel = OTH0; end
      PcW'(46): begin op = OpMac; a_sel = OQ2; b_sel = OTH2; end
      PcW'(47): begin op = OpMac; a_sel = OQ3; b_sel = OTH1; neg = 1'b1; wr = 1'b1; a_dst = 5'(OQU1); ct = CtQuat; end
      PcW'(48): begin op = OpMac; a_sel = OQ2; b_sel = OK2P31; first = 1'b1; end
      PcW'(49): begin op = OpMac; a_sel = OQ0; b_sel = OTH1; end
      PcW'(50): begin op = OpMac; a_sel = OQ1; b_sel = OTH2; neg = 1'b1; end
      PcW'(51): begin op = OpMac; a_sel = OQ3; b_sel = OTH0; wr = 1'b1; a_dst = 5'(OQU2); ct = CtQuat; end
      PcW'(52): begin op = OpMac; a_sel = OQ3; b_sel = OK2P31; first = 1'b1; end
      PcW'(53): begin op = OpMac; a_sel = OQ0; b_sel = OTH2; end
      PcW'(54): begin op = OpMac; a_sel = OQ1; b_sel = OTH1; end
      PcW'(55): begin op = OpMac; a_sel = OQ2; b_sel = OTH0; neg = 1'b1; wr = 1'b1; a_dst = 5'(OQU3); ct = CtQuat; nrm = 1'b1; end
      PcW'(56): begin op = OpNorm; src = SrcQu; dst = DstQ; end

      default: begin op = OpEnd; end
    endcase
  end

  // ---- state ---------------------------------------------------------------------------------
  state_e                    state_q, state_d;
  logic        [NumR*SW-1:0] r_q, r_d;          // operand registers, register k at [SW*k +: SW]
  logic signed [AccW-1:0]    acc_q, acc_d;
  logic signed [GainW-1:0]   gain_q, gain_d;
  logic                      init_q, init_d, rate_rec_q, rate_rec_d;
  logic signed [TrigW-1:0]   acc_trig_q, acc_trig_d, mag_trig_q, mag_trig_d;
  logic signed [TrigW-1:0]   acc_tout_q, acc_tout_d, mag_tout_q, mag_tout_d;
  logic        [5:0]         fl_q, fl_d;
  logic                      sat_q, sat_d, zero_q, zero_d, restart_q, restart_d;
  logic                      reject_off_q, reject_off_d;
  logic                      pass_mag_q, pass_mag_d;   // the feedback runs for the magnetometer (else the accelerometer)
  logic                      done;

  // ---- operand fetch -------------------------------------------------------------------------
  function automatic logic signed [RW-1:0] operand(input logic [5:0] sel,
                                                   input logic signed [RW-1:0] rsel,
                                                   input logic [3*RW-1:0] fsum,
                                                   input logic [3*CalW-1:0] gyro,
                                                   input logic [3*MagW-1:0] mag,
                                                   input logic [3*GScaleW-1:0] gscale,
                                                   input logic signed [GainW-1:0] gain);
    logic signed [RW-1:0] v;
    v = '0;
    if (sel < 6'd32) begin
      v = rsel;
    end else begin
      case (sel)
        OGYRO0:  v = RW'($signed(gyro[0 +: CalW]));
        OGYRO1:  v = RW'($signed(gyro[CalW +: CalW]));
        OGYRO2:  v = RW'($signed(gyro[2*CalW +: CalW]));
        OMAG0:   v = RW'($signed(mag[0 +: MagW]));
        OMAG1:   v = RW'($signed(mag[MagW +: MagW]));
        OMAG2:   v = RW'($signed(mag[2*MagW +: MagW]));
        OGSCALE0: v = RW'($signed(gscale[0 +: GScaleW]));
        OGSCALE1: v = RW'($signed(gscale[GScaleW +: GScaleW]));
        OGSCALE2: v = RW'($signed(gscale[2*GScaleW +: GScaleW]));
        OGAIN:   v = RW'(gain);
        OFSUM0:  v = $signed(fsum[RW*0 +: RW]);
        OFSUM1:  v = $signed(fsum[RW*1 +: RW]);
        OFSUM2:  v = $signed(fsum[RW*2 +: RW]);
        OK2P31:  v = RW'(1) <<< (QuF - QuatF);   // q * 2^(QuF - QuatF): q aligned to q (x) theta
        default: v = '0;
      endcase
    end
    operand = v;
  endfunction

  // Register k as a 32-bit normalization input (C, GM and QU hold 32-bit formats).
  function automatic logic [31:0] reg32(input logic [NumR*SW-1:0] r, input logic [31:0] k);
    reg32 = r[SW*k +: 32];
  endfunction

  // ---- normalization unit --------------------------------------------------------------------
  logic                         norm_start, norm_done, norm_zero;
  logic        [4*32-1:0]       norm_v;
  logic        [4*UnitW-1:0]    norm_u;
  logic signed [MulW-1:0]       norm_a, norm_b;
  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_norm_v
    logic [4*32-1:0] norm_v_c;
    norm_v_c = '0;
    case (src)
      SrcMeas: begin
        if (pass_mag_q) begin
          for (int i = 0; i < 3; i++) norm_v_c[32*i +: 32] = reg32(r_q, 32'(OGM0) + i);
        end else begin
          for (int i = 0; i < 3; i++) norm_v_c[32*i +: 32] = 32'($signed(acc_i[CalW*i +: CalW]));
        end
      end
      SrcC:   for (int i = 0; i < 3; i++) norm_v_c[32*i +: 32] = reg32(r_q, 32'(OC0) + i);
      default: for (int i = 0; i < 4; i++) norm_v_c[32*i +: 32] = reg32(r_q, 32'(OQU0) + i);
    endcase
    norm_v = norm_v_c;
  end
  // The isqrt formats (mantissa, seed table, Newton steps) are wf_normalize's own package defaults.
  wf_normalize #(
    .N(4), .VW(32), .UnitW(UnitW), .UnitF(UnitF), .UnitQuant(UnitQuant), .UnitOvf(UnitOvf), .MulW(MulW)
  ) u_norm (
    .clk_i, .rst_ni,
    .start_i (norm_start),
    .v_i     (norm_v),
    .u_o     (norm_u),
    .zero_o  (norm_zero),
    .done_o  (norm_done),
    .mul_a_o (norm_a),
    .mul_b_o (norm_b),
    .mul_p_i
  );

  // ---- multiply-accumulate and the casts -------------------------------------------------------
  logic signed [RW-1:0]   opa, opb;
  // Register operands through constant part-selects only: a plain 32:1 mux per operand.
  logic signed [RW-1:0] ra, rb;
  // b's register: HM sits 3 entries above HG, so the magnetometer pass adds 3 to an HG select (bh).
  logic [4:0] b_idx;
  assign b_idx = (bh && pass_mag_q) ? (b_sel[4:0] + 5'(OHM0 - OHG0)) : b_sel[4:0];
  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_ra
    logic signed [RW-1:0] ra_c;
    logic signed [RW-1:0] rb_c;
    ra_c = '0;
    rb_c = '0;
    for (int k = 0; k < NumR; k++) begin
      if (a_sel[4:0] == 5'(k)) ra_c = RW'($signed(r_q[SW*k +: SW]));
      if (b_idx == 5'(k)) rb_c = RW'($signed(r_q[SW*k +: SW]));
    end
    ra = ra_c;
    rb = rb_c;
  end
  // fb_acc + fb_mag, the feedback sum of the half-angle step.
  logic [3*RW-1:0] fsum;
  assign fsum[0 +: RW]    = RW'($signed(r_q[SW*32'(OFA0) +: SW])) + RW'($signed(r_q[SW*32'(OFM0) +: SW]));
  assign fsum[RW +: RW]   = RW'($signed(r_q[SW*32'(OFA1) +: SW])) + RW'($signed(r_q[SW*32'(OFM1) +: SW]));
  assign fsum[2*RW +: RW] = RW'($signed(r_q[SW*32'(OFA2) +: SW])) + RW'($signed(r_q[SW*32'(OFM2) +: SW]));
  assign opa = operand(a_sel, ra, fsum, gyro_i, mag_i, gyro_scale_i, gain_q);
  assign opb = operand(b_sel, rb, fsum, gyro_i, mag_i, gyro_scale_i, gain_q);
  assign mul_a_o = (state_q == StNormWait) ? norm_a : opa;
  assign mul_b_o = (state_q == StNormWait) ? norm_b : opb;

  logic signed [AccW-1:0] prod, base, mac;
  assign prod = shl ? (AccW'(mul_p_i) <<< ShlAmt) : AccW'(mul_p_i);
  assign base = first ? (init_half ? -(AccW'(1) <<< (PF - 1)) : '0) : acc_q;
  assign mac  = neg ? (base - prod) : (base + prod);

  logic signed [UnitW-1:0] c_unit;
  logic signed [GmW-1:0]   c_gm;
  logic signed [ThW-1:0]   c_th;
  logic signed [QuatW-1:0] c_quat;
  logic                    o_unit, o_gm, o_th, o_quat;
  wf_fx_resize #(.InW(AccW), .InF(PF), .OutW(UnitW), .OutF(UnitF), .Quant(UnitQuant), .Ovf(UnitOvf))
    u_cast_unit (.in_i (mac), .out_o (c_unit), .ovf_o (o_unit));
  wf_fx_resize #(.InW(AccW), .InF(GmSrcF), .OutW(GmW), .OutF(GmF), .Quant(GmQuant), .Ovf(GmOvf))
    u_cast_gm (.in_i (mac), .out_o (c_gm), .ovf_o (o_gm));
  wf_fx_resize #(.InW(AccW), .InF(PF), .OutW(ThW), .OutF(ThF), .Quant(ThQuant), .Ovf(ThOvf))
    u_cast_th (.in_i (mac), .out_o (c_th), .ovf_o (o_th));
  wf_fx_resize #(.InW(AccW), .InF(QuF), .OutW(QuatW), .OutF(QuatF), .Quant(QuatQuant), .Ovf(QuatOvf))
    u_cast_quat (.in_i (mac), .out_o (c_quat), .ovf_o (o_quat));

  // The register-file write of a MAC micro-op: the cast selected by ct, and its clip flag.
  logic signed [SW-1:0] wdata;
  logic                 wovf;
  always_comb begin
    case (ct)
      CtUnit:  begin wdata = SW'(c_unit); wovf = o_unit; end
      CtGm:    begin wdata = SW'(c_gm);   wovf = o_gm;   end
      CtTh:    begin wdata = SW'(c_th);   wovf = o_th;   end
      CtQuat:  begin wdata = SW'(c_quat); wovf = o_quat; end
      default: begin wdata = SW'(mac);    wovf = 1'b0;   end  // no micro-op writes without a cast
    endcase
  end

  // ---- start cycle: over-range restart and gain ramp --------------------------------------------
  logic                    over;
  logic signed [GainW+1:0] ramp_wide;
  logic signed [GainW-1:0] ramp;
  logic                    ramp_ovf;
  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_over
    logic over_c;
    over_c = 1'b0;
    for (int i = 0; i < 3; i++) begin
      if ((CalW + 2)'($signed(gyro_i[CalW*i +: CalW])) > (CalW + 2)'(gyro_range_i) ||
          -((CalW + 2)'($signed(gyro_i[CalW*i +: CalW]))) > (CalW + 2)'(gyro_range_i)) begin
        over_c = 1'b1;
      end
    end
    over = over_c;
  end
  assign ramp_wide = (over ? (GainW + 2)'(gain_init_i) : (GainW + 2)'(gain_q)) - (GainW + 2)'(gain_step_i);
  wf_fx_resize #(.InW(GainW + 2), .InF(GainF), .OutW(GainW), .OutF(GainF), .Quant(GainQuant), .Ovf(GainOvf))
    u_cast_gain (.in_i (ramp_wide), .out_o (ramp), .ovf_o (ramp_ovf));

  // ---- rejection and recovery (x-io FusionAhrsUpdate) -----------------------------------------
  logic signed [TrigW-1:0] period_s;
  assign period_s = TrigW'($signed({1'b0, period_i}));

  logic                    acc_sel_mag;   // accept step of the magnetometer (else accelerometer)
  logic signed [TrigW-1:0] trig_in, tout_in, trig_out, tout_out, trig_step;
  logic                    used0, used, recovered;
  logic signed [ThrW-1:0]  thr;
  assign acc_sel_mag = pass_mag_q;
  assign trig_in = acc_sel_mag ? mag_trig_q : acc_trig_q;
  assign tout_in = acc_sel_mag ? mag_tout_q : acc_tout_q;
  assign thr     = acc_sel_mag ? mag_reject_i : acc_reject_i;
  // Continuous assignments, so that no value is set twice (docs/chip-pins.md, "Icarus").
  assign used0     = init_q | reject_off_q | (acc_q <= (AccW'(thr) <<< ThrShift));
  assign trig_step = used0 ? (trig_in - TrigW'(9)) : (trig_in + TrigW'(1));
  assign recovered = (trig_step > tout_in) && !used0;
  assign used      = used0 || (trig_step > tout_in);
  assign tout_out  = (trig_step > tout_in) ? '0 : period_s;
  // Clamp to [0, period].
  assign trig_out  = (trig_step < 0) ? '0 : (trig_step > period_s) ? period_s : trig_step;

  // ---- sequencer -------------------------------------------------------------------------------
  logic cond_true;
  always_comb begin
    case (cond)
      CondAccZero:   cond_true = (acc_i == '0);
      CondMagZero:   cond_true = (mag_i == '0);
      CondDotNonNeg: cond_true = (mac >= 0);  // in the dot product's last MAC
      CondNormZero:  cond_true = norm_zero;   // held by wf_normalize from its shift step to the next start
      default:       cond_true = pass_mag_q || (mag_i == '0);  // CondRet: the feedback's return to L_TH
    endcase
  end

  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_state
    state_e state_d_c;
    logic [PcW-1:0] pc_d_c;
    logic [NumR*SW-1:0] r_d_c;
    logic signed [AccW-1:0] acc_d_c;
    logic signed [GainW-1:0] gain_d_c;
    logic init_d_c;
    logic rate_rec_d_c;
    logic signed [TrigW-1:0] acc_trig_d_c;
    logic signed [TrigW-1:0] mag_trig_d_c;
    logic signed [TrigW-1:0] acc_tout_d_c;
    logic signed [TrigW-1:0] mag_tout_d_c;
    logic [5:0] fl_d_c;
    logic sat_d_c;
    logic zero_d_c;
    logic restart_d_c;
    logic reject_off_d_c;
    logic pass_mag_d_c;
    logic norm_start_c;
    logic done_c;
    logic clear_rej_c;
    logic end_pass_c;
    state_d_c      = state_q;
    pc_d_c         = pc_q;
    r_d_c          = r_q;
    acc_d_c        = acc_q;
    gain_d_c       = gain_q;
    init_d_c       = init_q;
    rate_rec_d_c   = rate_rec_q;
    acc_trig_d_c   = acc_trig_q;
    mag_trig_d_c   = mag_trig_q;
    acc_tout_d_c   = acc_tout_q;
    mag_tout_d_c   = mag_tout_q;
    fl_d_c         = fl_q;
    sat_d_c        = sat_q;
    zero_d_c       = zero_q;
    restart_d_c    = restart_q;
    reject_off_d_c = reject_off_q;
    pass_mag_d_c   = pass_mag_q;
    norm_start_c   = 1'b0;
    done_c         = 1'b0;
    clear_rej_c    = 1'b0;
    end_pass_c     = 1'b0;
    case (state_q)
      // The start cycle (start_i, wf_top's previous block in its last step) does the start work: it
      // reads only the settings and gyro_i, which wf_calib computes combinationally from the latched
      // record, so the micro-program runs from the next cycle.
      StIdle: if (start_i) begin
        sat_d_c     = 1'b0;
        zero_d_c    = 1'b0;
        restart_d_c = over;
        init_d_c    = init_q;
        if (over) begin
          gain_d_c     = gain_init_i;
          init_d_c     = 1'b1;
          rate_rec_d_c = 1'b1;
          clear_rej_c  = 1'b1;
        end
        if (over || init_q) begin
          gain_d_c = ramp;
          sat_d_c  = ramp_ovf;
          if (ramp < gain_i || gain_i == '0) begin
            gain_d_c     = gain_i;
            init_d_c     = 1'b0;
            rate_rec_d_c = 1'b0;
          end
        end
        reject_off_d_c = (gain_i == '0) || (period_i == '0);
        pass_mag_d_c   = 1'b0;
        for (int i = 0; i < 3; i++) begin
          r_d_c[SW*(32'(OFA0) + i) +: SW] = '0;
          r_d_c[SW*(32'(OFM0) + i) +: SW] = '0;
        end
        fl_d_c    = '0;
        fl_d_c[FlAccIgn] = 1'b1;
        fl_d_c[FlMagIgn] = 1'b1;
        pc_d_c    = '0;
        state_d_c = StRun;
      end
      StRun: begin
        pc_d_c = pc_q + PcW'(1);
        case (op)
          OpMac: begin
            acc_d_c = mac;
            if (wr) begin
              for (int k = 0; k < NumR; k++) begin
                if (a_dst == 5'(k)) r_d_c[SW*k +: SW] = wdata;
              end
              sat_d_c = sat_q | wovf;
            end
          end
          OpJmpIf: begin end  // taken below
          OpNorm: begin  // not reached: the step before a normalization starts it (below)
            norm_start_c = 1'b1;
            pc_d_c       = pc_q;
            state_d_c    = StNormWait;
          end
          OpAccept: begin
            if (acc_sel_mag) begin
              mag_trig_d_c = trig_out;
              mag_tout_d_c = tout_out;
            end else begin
              acc_trig_d_c = trig_out;
              acc_tout_d_c = tout_out;
            end
            if (used) begin
              for (int i = 0; i < 3; i++) begin
                if (acc_sel_mag) begin
                  r_d_c[SW*(32'(OFM0) + i) +: SW] = r_q[SW*(32'(OC0) + i) +: SW];
                end else begin
                  r_d_c[SW*(32'(OFA0) + i) +: SW] = r_q[SW*(32'(OC0) + i) +: SW];
                end
              end
              fl_d_c[acc_sel_mag ? FlMagIgn : FlAccIgn] = 1'b0;
            end
            if (recovered) begin
              fl_d_c[acc_sel_mag ? FlMagRec : FlAccRec] = 1'b1;
            end
          end
          default: begin  // OpEnd (not in the ROM: normalizing q ends the pass, in StNormWr)
            end_pass_c = 1'b1;
          end
        endcase
        // A jump, or one folded into this MAC or accept step (its condition reads only inputs and
        // registers, not the step's result); else the normalization the next entry names starts now, so
        // that its first square is in the next cycle.
        if ((op == OpJmpIf || jmp) && cond_true) begin
          pc_d_c = target;
        end else if (nrm) begin
          norm_start_c = 1'b1;
          state_d_c    = StNormWait;
        end else if (call) begin
          norm_start_c = 1'b1;
          pc_d_c       = target;
          pass_mag_d_c = 1'b1;
          state_d_c    = StNormWait;
        end
      end
      // A 3-vector's unit vector is written back in the normalization's last cycle: wf_normalize (N = 4)
      // computes the zero fourth component last, so u_o holds the first three by then. The attitude
      // (all four components) is written back in the next cycle, which also ends the pass: normalizing
      // q is the micro-program's last operation (so the ROM has no OpEnd entry).
      StNormWait: begin
        if (norm_done) begin
          if (norm_zero) begin
            zero_d_c = 1'b1;
          end
          if (dst == DstQ) begin
            state_d_c = StNormWr;
          end else begin
            for (int i = 0; i < 3; i++) begin
              if (dst == DstV) r_d_c[SW*(32'(OV0) + i) +: SW] = SW'($signed(norm_u[UnitW*i +: UnitW]));
              else             r_d_c[SW*(32'(OC0) + i) +: SW] = SW'($signed(norm_u[UnitW*i +: UnitW]));
            end
            // the zero-vector exit folded into the normalization (CondNormZero)
            pc_d_c    = (jmp && cond_true) ? target : pc_q + PcW'(1);
            state_d_c = StRun;
          end
        end
      end
      StNormWr: begin
        if (!norm_zero) begin
          for (int i = 0; i < 4; i++) r_d_c[SW*(32'(OQ0) + i) +: SW] = SW'($signed(norm_u[UnitW*i +: UnitW]));
        end
        end_pass_c = 1'b1;
      end
      default: state_d_c = StIdle;
    endcase
    // The end of a pass: the filter's flags are published, and the block is done and idle.
    if (end_pass_c) begin
      fl_d_c[FlInit]    = init_q;
      fl_d_c[FlRateRec] = rate_rec_q;
      pc_d_c    = '0;
      done_c    = 1'b1;
      state_d_c = StIdle;
    end
    if (init_i) begin
      r_d_c[SW*OQ0[4:0] +: SW] = SW'(1) <<< QuatF;
      r_d_c[SW*OQ1[4:0] +: SW] = '0;
      r_d_c[SW*OQ2[4:0] +: SW] = '0;
      r_d_c[SW*OQ3[4:0] +: SW] = '0;
      gain_d_c     = gain_init_i;
      init_d_c     = 1'b1;
      rate_rec_d_c = 1'b0;
      clear_rej_c  = 1'b1;
      fl_d_c       = '0;
    end
    // A filter (re)start, by init_i or by the rate-recovery restart in StIdle, clears the rejection
    // counters and times out both sources at once.
    if (clear_rej_c) begin
      acc_trig_d_c = '0;
      mag_trig_d_c = '0;
      acc_tout_d_c = period_s;
      mag_tout_d_c = period_s;
    end
    state_d      = state_d_c;
    pc_d         = pc_d_c;
    r_d          = r_d_c;
    acc_d        = acc_d_c;
    gain_d       = gain_d_c;
    init_d       = init_d_c;
    rate_rec_d   = rate_rec_d_c;
    acc_trig_d   = acc_trig_d_c;
    mag_trig_d   = mag_trig_d_c;
    acc_tout_d   = acc_tout_d_c;
    mag_tout_d   = mag_tout_d_c;
    fl_d         = fl_d_c;
    sat_d        = sat_d_c;
    zero_d       = zero_d_c;
    restart_d    = restart_d_c;
    reject_off_d = reject_off_d_c;
    pass_mag_d   = pass_mag_d_c;
    norm_start   = norm_start_c;
    done         = done_c;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q      <= StIdle;
      pc_q         <= '0;
      init_q       <= 1'b1;
      rate_rec_q   <= 1'b0;
      fl_q         <= '0;
      sat_q        <= 1'b0;
      zero_q       <= 1'b0;
      restart_q    <= 1'b0;
      reject_off_q <= 1'b0;
      pass_mag_q   <= 1'b0;
    end else begin
      state_q      <= state_d;
      pc_q         <= pc_d;
      init_q       <= init_d;
      rate_rec_q   <= rate_rec_d;
      fl_q         <= fl_d;
      sat_q        <= sat_d;
      zero_q       <= zero_d;
      restart_q    <= restart_d;
      reject_off_q <= reject_off_d;
      pass_mag_q   <= pass_mag_d;
    end
  end

  // The operand registers, the accumulator, the gain and the rejection counters need no reset value:
  // temporaries are written in every run before they are read (the filtered vectors are cleared in
  // the start cycle), and the attitude, the gain and the counters are set by init_i, which wf_top raises in
  // the first cycle after every reset (docs/rtl.md, "Flops without reset"). The operand registers come
  // first (lowest bits), so their 32-bit entries stay word-aligned in a simulator's copy of the vector
  // (docs/rtl.md, "Co-simulation speed").
  wf_dff_nr #(.W(NumR * SW + AccW + GainW + 4 * TrigW)) u_data (
    .clk_i,
    .d_i ({acc_d, gain_d, acc_trig_d, mag_trig_d, acc_tout_d, mag_tout_d, r_d}),
    .q_o ({acc_q, gain_q, acc_trig_q, mag_trig_q, acc_tout_q, mag_tout_q, r_q})
  );

  for (genvar i = 0; i < 4; i++) begin : g_q
    assign q_o[QuatW*i +: QuatW] = QuatW'(r_q[SW*(32'(OQ0) + i) +: SW]);
  end
  assign flags_o   = fl_q;
  assign sat_o     = sat_q;
  assign zero_o    = zero_q;
  assign restart_o = restart_q;
  assign done_o    = done;
endmodule
