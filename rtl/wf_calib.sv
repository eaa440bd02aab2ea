// wf_calib: IMU calibration (eq 3.3). Operation sequence of model/datapath/calib.cpp
// (docs/model.md, "calib"):
//   acc_i  = ImuCal(raw_i * 2^OffF - acc_off_i)        gyro_i = ImuCal(raw_i * 2^OffF - gyro_off_i)
//   mag_i  = MagCal(b_i * 2^(SF - BF) + sum_j S_ij * raw_j)                    (in F(SF), one cast)
//   mag    = 0 when any |raw_j| >= MagClip (a saturated magnetometer carries no direction)
// Iterative: the nine S_ij * raw_j products on the shared multiplier, 9 cycles; acc/gyro clip flags in
// the first. acc_o and gyro_o are combinational (raw minus offset, cast), not latched copies: wf_top holds
// the record and the settings from the start of this block until the sample's end (docs/rtl.md, "Input
// record contract").
module wf_calib #(
  parameter int RawW     = wf_formats_pkg::ImuRawW,
  parameter int OffW     = wf_formats_pkg::ImuOffsetW,
  parameter int OffF     = wf_formats_pkg::ImuOffsetF,
  parameter int CalW     = wf_formats_pkg::ImuCalW,
  parameter int CalF     = wf_formats_pkg::ImuCalF,
  parameter int CalQuant = wf_formats_pkg::ImuCalQuant,
  parameter int CalOvf   = wf_formats_pkg::ImuCalOvf,
  parameter int SW       = wf_formats_pkg::MagScaleW,
  parameter int SF       = wf_formats_pkg::MagScaleF,
  parameter int BW       = wf_formats_pkg::MagOffsetW,
  parameter int BF       = wf_formats_pkg::MagOffsetF,
  parameter int MagW     = wf_formats_pkg::MagCalW,
  parameter int MagF     = wf_formats_pkg::MagCalF,
  parameter int MagQuant = wf_formats_pkg::MagCalQuant,
  parameter int MagOvf   = wf_formats_pkg::MagCalOvf,
  parameter int ClipW    = wf_formats_pkg::Count16W,
  parameter int MulW     = wf_formats_pkg::MulW
) (
  input  logic                         clk_i,
  input  logic                         rst_ni,
  input  logic                         start_i,   // inputs held until done_o
  input  logic        [3*RawW-1:0]     acc_i,     // x, y, z; element k at [RawW*k +: RawW]
  input  logic        [3*RawW-1:0]     gyro_i,
  input  logic        [3*RawW-1:0]     mag_i,
  input  logic        [3*OffW-1:0]     acc_off_i,
  input  logic        [3*OffW-1:0]     gyro_off_i,
  input  logic        [9*SW-1:0]       mag_s_i,   // row-major S
  input  logic        [3*BW-1:0]       mag_b_i,
  input  logic        [ClipW-1:0]      mag_clip_i, // unsigned code
  output logic        [3*CalW-1:0]     acc_o,     // combinational, from acc_i and acc_off_i
  output logic        [3*CalW-1:0]     gyro_o,    // combinational, from gyro_i and gyro_off_i
  output logic        [3*MagW-1:0]     mag_o,
  output logic                         sat_o,     // a cast clipped during the last pass
  output logic                         done_o,
  output logic signed [MulW-1:0]       mul_a_o,
  output logic signed [MulW-1:0]       mul_b_o,
  input  logic signed [2*MulW-1:0]     mul_p_i
);
  localparam int Steps  = 9;
  localparam int BShift = SF - BF;                // b aligned to the products' F(SF)
  localparam int AccW   = 2 * MulW + 3;           // b plus three products
  localparam int DiffW  = RawW + OffF + 2 + OffW; // raw * 2^OffF - offset, with margin

  logic [3:0] step;
  logic       busy;
  logic       last;
  wf_seq #(.Steps(Steps)) u_seq (
    .clk_i, .rst_ni, .start_i,
    .busy_o (busy),
    .step_o (step),
    .done_o (last)
  );

  // Step k = 3*i + j: row i, column j.
  logic [1:0] row, col;
  always_comb begin
    case (step)
      4'd0: begin row = 2'd0; col = 2'd0; end
      4'd1: begin row = 2'd0; col = 2'd1; end
      4'd2: begin row = 2'd0; col = 2'd2; end
      4'd3: begin row = 2'd1; col = 2'd0; end
      4'd4: begin row = 2'd1; col = 2'd1; end
      4'd5: begin row = 2'd1; col = 2'd2; end
      4'd6: begin row = 2'd2; col = 2'd0; end
      4'd7: begin row = 2'd2; col = 2'd1; end
      4'd8: begin row = 2'd2; col = 2'd2; end
      default: begin row = 2'd0; col = 2'd0; end
    endcase
  end

  assign mul_a_o = MulW'($signed(mag_s_i[SW*step +: SW]));  // step = 3 * row + col
  assign mul_b_o = MulW'($signed(mag_i[RawW*col +: RawW]));

  logic signed [AccW-1:0] mac_q, mac_d, base, sum;
  assign base = (col == 2'd0) ? (AccW'($signed(mag_b_i[BW*row +: BW])) <<< BShift) : mac_q;
  assign sum  = base + AccW'(mul_p_i);

  logic signed [MagW-1:0] mag_cast;
  logic                   mag_ovf;
  wf_fx_resize #(
    .InW(AccW), .InF(SF), .OutW(MagW), .OutF(MagF), .Quant(MagQuant), .Ovf(MagOvf)
  ) u_cast_mag (
    .in_i (sum), .out_o (mag_cast), .ovf_o (mag_ovf)
  );

  // Clipped magnetometer: any |raw| >= MagClip (|raw| needs one bit more than raw for -2^(RawW-1)).
  localparam int AbsW = (RawW + 1 > ClipW) ? RawW + 1 : ClipW;
  logic [2:0] mag_at_clip;
  logic       mag_clipped;
  for (genvar i = 0; i < 3; i++) begin : g_clip
    logic signed [RawW:0] raw_ext;
    logic        [AbsW-1:0] raw_abs;
    assign raw_ext        = (RawW + 1)'($signed(mag_i[RawW*i +: RawW]));
    assign raw_abs        = AbsW'(raw_ext[RawW] ? -raw_ext : raw_ext);
    assign mag_at_clip[i] = raw_abs >= AbsW'(mag_clip_i);
  end
  assign mag_clipped = |mag_at_clip;

  // raw - offset for accelerometer and gyroscope: six exact differences, cast to ImuCal.
  logic        [3*CalW-1:0]    acc_cast, gyro_cast;
  logic        [5:0]           off_ovf;
  for (genvar i = 0; i < 3; i++) begin : g_off
    logic signed [DiffW-1:0] acc_diff, gyro_diff;
    assign acc_diff  = (DiffW'($signed(acc_i[RawW*i +: RawW])) <<< OffF) - DiffW'($signed(acc_off_i[OffW*i +: OffW]));
    assign gyro_diff = (DiffW'($signed(gyro_i[RawW*i +: RawW])) <<< OffF) - DiffW'($signed(gyro_off_i[OffW*i +: OffW]));
    wf_fx_resize #(
      .InW(DiffW), .InF(OffF), .OutW(CalW), .OutF(CalF), .Quant(CalQuant), .Ovf(CalOvf)
    ) u_cast_acc (
      .in_i (acc_diff), .out_o (acc_cast[CalW*i +: CalW]), .ovf_o (off_ovf[i])
    );
    wf_fx_resize #(
      .InW(DiffW), .InF(OffF), .OutW(CalW), .OutF(CalF), .Quant(CalQuant), .Ovf(CalOvf)
    ) u_cast_gyro (
      .in_i (gyro_diff), .out_o (gyro_cast[CalW*i +: CalW]), .ovf_o (off_ovf[3+i])
    );
  end

  logic [3*MagW-1:0] mag_q, mag_d;
  logic                        sat_q, sat_d;

  // Next state as continuous assignments, not an always_comb that sets a default and then ORs into it:
  // no intermediate value reaches another process (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  logic sat_step;
  assign sat_step = busy && (((step == 4'd0) && (|off_ovf)) || ((col == 2'd2) && mag_ovf && !mag_clipped));
  assign sat_d    = (start_i && !busy) ? 1'b0 : (sat_q | sat_step);
  assign mac_d    = (busy && (col != 2'd2)) ? sum : mac_q;
  for (genvar i = 0; i < 3; i++) begin : g_mag
    assign mag_d[MagW*i +: MagW] = (busy && (col == 2'd2) && (row == 2'(i))) ? (mag_clipped ? '0 : mag_cast)
                                                                           : mag_q[MagW*i +: MagW];
  end

  wf_dff #(.W(1)) u_state (
    .clk_i, .rst_ni,
    .d_i (sat_d),
    .q_o (sat_q)
  );
  // The accumulator and the calibrated magnetometer are written in every run before they are read (the
  // AHRS runs after this block): no reset value needed (docs/rtl.md, "Flops without reset").
  wf_dff_nr #(.W(AccW + 3 * MagW)) u_data (
    .clk_i,
    .d_i ({mac_d, mag_d}),
    .q_o ({mac_q, mag_q})
  );

  assign acc_o  = acc_cast;
  assign gyro_o = gyro_cast;
  assign mag_o  = mag_q;
  assign sat_o  = sat_q;
  assign done_o = last;
endmodule
