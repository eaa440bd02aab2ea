// wf_top: the capsule datapath chip (docs/rtl.md). Register interface for the settings, a valid/ready
// input stream of chip I/O records (one port per record field, model/formats/fields.def), a valid/ready
// output stream, sticky status bits. Blocks run one after another on one shared multiplier:
//   calib -> ahrs -> heading -> flow_accum -> fusion   (the model's order, model/datapath/datapath.cpp)
// Register map: addresses 0 .. RegCount-1 are the settings (registers.def order, clamped on write, sticky
// RegClamp); RegCount reads the sticky status and a write clears it; RegCount+1 (write) resets the block
// states (model Datapath::reset_state). Writes are accepted while the datapath is idle (reg_ready_o), so
// a write always takes effect from the next sample, as in the model. Other addresses set reg_err_o.
module wf_top (
  input  logic        clk_i,
  input  logic        rst_ni,
  // register interface
  input  logic        reg_req_i,
  input  logic        reg_we_i,
  input  logic [wf_formats_pkg::RegAddrW-1:0] reg_addr_i,
  input  logic signed [31:0] reg_wdata_i,
  output logic        reg_ready_o,
  output logic [31:0] reg_rdata_o,
  output logic        reg_err_o,
  // sample streams
  input  logic        in_valid_i,
  output logic        in_ready_o,
  output logic        out_valid_o,
  input  logic        out_ready_i,
  input  logic signed [wf_formats_pkg::FieldAccelXW-1:0] accel_x_i,
  input  logic signed [wf_formats_pkg::FieldAccelYW-1:0] accel_y_i,
  input  logic signed [wf_formats_pkg::FieldAccelZW-1:0] accel_z_i,
  input  logic signed [wf_formats_pkg::FieldGyroXW-1:0] gyro_x_i,
  input  logic signed [wf_formats_pkg::FieldGyroYW-1:0] gyro_y_i,
  input  logic signed [wf_formats_pkg::FieldGyroZW-1:0] gyro_z_i,
  input  logic signed [wf_formats_pkg::FieldMagXW-1:0] mag_x_i,
  input  logic signed [wf_formats_pkg::FieldMagYW-1:0] mag_y_i,
  input  logic signed [wf_formats_pkg::FieldMagZW-1:0] mag_z_i,
  input  logic signed [wf_formats_pkg::FieldCam0DxW-1:0] cam0_dx_i,
  input  logic signed [wf_formats_pkg::FieldCam0DyW-1:0] cam0_dy_i,
  input  logic [wf_formats_pkg::FieldCam0SqualW-1:0] cam0_squal_i,
  input  logic signed [wf_formats_pkg::FieldCam1DxW-1:0] cam1_dx_i,
  input  logic signed [wf_formats_pkg::FieldCam1DyW-1:0] cam1_dy_i,
  input  logic [wf_formats_pkg::FieldCam1SqualW-1:0] cam1_squal_i,
  input  logic signed [wf_formats_pkg::FieldCam2DxW-1:0] cam2_dx_i,
  input  logic signed [wf_formats_pkg::FieldCam2DyW-1:0] cam2_dy_i,
  input  logic [wf_formats_pkg::FieldCam2SqualW-1:0] cam2_squal_i,
  input  logic signed [wf_formats_pkg::FieldCam3DxW-1:0] cam3_dx_i,
  input  logic signed [wf_formats_pkg::FieldCam3DyW-1:0] cam3_dy_i,
  input  logic [wf_formats_pkg::FieldCam3SqualW-1:0] cam3_squal_i,
  input  logic [wf_formats_pkg::FieldFixValidW-1:0] fix_valid_i,
  input  logic signed [wf_formats_pkg::FieldFixPxW-1:0] fix_px_i,
  input  logic signed [wf_formats_pkg::FieldFixPyW-1:0] fix_py_i,
  input  logic signed [wf_formats_pkg::FieldFixPzW-1:0] fix_pz_i,
  input  logic signed [wf_formats_pkg::FieldFixMxW-1:0] fix_mx_i,
  input  logic signed [wf_formats_pkg::FieldFixMyW-1:0] fix_my_i,
  input  logic signed [wf_formats_pkg::FieldFixMzW-1:0] fix_mz_i,
  output logic signed [wf_formats_pkg::FieldQWW-1:0] q_w_o,
  output logic signed [wf_formats_pkg::FieldQXW-1:0] q_x_o,
  output logic signed [wf_formats_pkg::FieldQYW-1:0] q_y_o,
  output logic signed [wf_formats_pkg::FieldQZW-1:0] q_z_o,
  output logic signed [wf_formats_pkg::FieldHXW-1:0] h_x_o,
  output logic signed [wf_formats_pkg::FieldHYW-1:0] h_y_o,
  output logic signed [wf_formats_pkg::FieldHZW-1:0] h_z_o,
  output logic signed [wf_formats_pkg::FieldDMxW-1:0] d_mx_o,
  output logic signed [wf_formats_pkg::FieldDistW-1:0] dist_o,
  output logic signed [wf_formats_pkg::FieldPXW-1:0] p_x_o,
  output logic signed [wf_formats_pkg::FieldPYW-1:0] p_y_o,
  output logic signed [wf_formats_pkg::FieldPZW-1:0] p_z_o,
  output logic signed [wf_formats_pkg::FieldAlphaW-1:0] alpha_o,
  output logic [wf_formats_pkg::FieldStatusW-1:0] status_o,
  output logic [wf_formats_pkg::FieldFlagsW-1:0] flags_o
);
  localparam int NumRegs   = wf_formats_pkg::RegCount;
  localparam int NumCams   = 4;
  localparam int MulW      = 34;
  localparam logic [wf_formats_pkg::RegAddrW-1:0] StatusAddr = wf_formats_pkg::RegAddrW'(NumRegs);
  localparam logic [wf_formats_pkg::RegAddrW-1:0] CtrlAddr   = wf_formats_pkg::RegAddrW'(NumRegs + 1);

  // ---- control --------------------------------------------------------------------------------
  typedef enum logic [3:0] {
    StInit, StIdle, StCalibGo, StCalib, StAhrsGo, StAhrs, StHeadGo, StHead, StFlowGo, StFlow,
    StFusionGo, StFusion, StOut
  } state_e;
  state_e state_q, state_d;

  // A bus write is taken while the datapath is idle and applied from a registered copy at the next
  // clock edge: no register, status or block logic then depends combinationally on the bus, which a
  // simulator would otherwise re-evaluate on every input change (docs/rtl.md, "Co-simulation speed").
  logic reg_take, status_clear, ctrl_init;
  logic reg_wr_q;
  logic [wf_formats_pkg::RegAddrW-1:0] reg_waddr_q;
  logic signed [31:0]                  reg_wdata_q;
  assign reg_ready_o  = (state_q == StIdle);
  assign reg_take     = reg_req_i && reg_we_i && reg_ready_o;
  assign status_clear = reg_wr_q && (reg_waddr_q == StatusAddr);
  assign ctrl_init    = reg_wr_q && (reg_waddr_q == CtrlAddr);
  assign reg_err_o    = reg_req_i && (reg_addr_i > CtrlAddr);
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      reg_wr_q    <= 1'b0;
      reg_waddr_q <= '0;
      reg_wdata_q <= '0;
    end else begin
      reg_wr_q <= reg_take;
      if (reg_take) begin
        reg_waddr_q <= reg_addr_i;
        reg_wdata_q <= reg_wdata_i;
      end
    end
  end

  // ---- registers ---------------------------------------------------------------------------------
  // BEGIN register file (generated by rtl/tools/gen_top_regs.py from model/formats/registers.def)
  logic [wf_formats_pkg::ImuOffsetW-1:0] reg_acc_off_x;
  logic [wf_formats_pkg::ImuOffsetW-1:0] reg_acc_off_y;
  logic [wf_formats_pkg::ImuOffsetW-1:0] reg_acc_off_z;
  logic [wf_formats_pkg::ImuOffsetW-1:0] reg_gyro_off_x;
  logic [wf_formats_pkg::ImuOffsetW-1:0] reg_gyro_off_y;
  logic [wf_formats_pkg::ImuOffsetW-1:0] reg_gyro_off_z;
  logic [wf_formats_pkg::MagScaleW-1:0] reg_mag_s00;
  logic [wf_formats_pkg::MagScaleW-1:0] reg_mag_s01;
  logic [wf_formats_pkg::MagScaleW-1:0] reg_mag_s02;
  logic [wf_formats_pkg::MagScaleW-1:0] reg_mag_s10;
  logic [wf_formats_pkg::MagScaleW-1:0] reg_mag_s11;
  logic [wf_formats_pkg::MagScaleW-1:0] reg_mag_s12;
  logic [wf_formats_pkg::MagScaleW-1:0] reg_mag_s20;
  logic [wf_formats_pkg::MagScaleW-1:0] reg_mag_s21;
  logic [wf_formats_pkg::MagScaleW-1:0] reg_mag_s22;
  logic [wf_formats_pkg::MagOffsetW-1:0] reg_mag_off_x;
  logic [wf_formats_pkg::MagOffsetW-1:0] reg_mag_off_y;
  logic [wf_formats_pkg::MagOffsetW-1:0] reg_mag_off_z;
  logic [wf_formats_pkg::GyroScaleW-1:0] reg_gyro_scale_r;
  logic [wf_formats_pkg::ImuCalW-1:0] reg_gyro_range;
  logic [wf_formats_pkg::GainDtW-1:0] reg_gain;
  logic [wf_formats_pkg::GainDtW-1:0] reg_gain_init;
  logic [wf_formats_pkg::GainDtW-1:0] reg_gain_step;
  logic [wf_formats_pkg::ThresholdW-1:0] reg_acc_reject;
  logic [wf_formats_pkg::ThresholdW-1:0] reg_mag_reject;
  logic [wf_formats_pkg::Count16W-1:0] reg_recovery_period;
  logic [wf_formats_pkg::SelectW-1:0] reg_squal_min;
  logic [wf_formats_pkg::SelectW-1:0] reg_cam_mask;
  logic [wf_formats_pkg::SelectW-1:0] reg_heading_axis;
  logic [wf_formats_pkg::SelectW-1:0] reg_dir_source;
  logic [wf_formats_pkg::SelectW-1:0] reg_fuse_enable;
  logic [wf_formats_pkg::DxCoefW-1:0] reg_dx_coef_r;
  logic [wf_formats_pkg::AlphaW-1:0] reg_alpha_min;
  logic [wf_formats_pkg::AlphaW-1:0] reg_alpha_max;
  logic [wf_formats_pkg::AlphaSlopeW-1:0] reg_alpha_slope_r;
  logic [wf_formats_pkg::FixPosW-1:0] reg_start_x;
  logic [wf_formats_pkg::FixPosW-1:0] reg_start_y;
  logic [wf_formats_pkg::FixPosW-1:0] reg_start_z;
  logic [wf_formats_pkg::Count16W-1:0] reg_mag_clip;
  logic [NumRegs-1:0]       reg_clamp;
  logic [32*NumRegs-1:0]    reg_rdata;   // register k at [32*k +: 32]
  wf_reg #(
    .W(wf_formats_pkg::ImuOffsetW), .Signed(wf_formats_pkg::ImuOffsetSigned), .Reset(wf_formats_pkg::RegResetAccOffX),
    .Lo(wf_formats_pkg::RegLoAccOffX), .Hi(wf_formats_pkg::RegHiAccOffX)
  ) u_reg_acc_off_x (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrAccOffX),
    .wdata_i (reg_wdata_q), .q_o (reg_acc_off_x), .clamp_o (reg_clamp[0]), .rdata_o (reg_rdata[32*0 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::ImuOffsetW), .Signed(wf_formats_pkg::ImuOffsetSigned), .Reset(wf_formats_pkg::RegResetAccOffY),
    .Lo(wf_formats_pkg::RegLoAccOffY), .Hi(wf_formats_pkg::RegHiAccOffY)
  ) u_reg_acc_off_y (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrAccOffY),
    .wdata_i (reg_wdata_q), .q_o (reg_acc_off_y), .clamp_o (reg_clamp[1]), .rdata_o (reg_rdata[32*1 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::ImuOffsetW), .Signed(wf_formats_pkg::ImuOffsetSigned), .Reset(wf_formats_pkg::RegResetAccOffZ),
    .Lo(wf_formats_pkg::RegLoAccOffZ), .Hi(wf_formats_pkg::RegHiAccOffZ)
  ) u_reg_acc_off_z (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrAccOffZ),
    .wdata_i (reg_wdata_q), .q_o (reg_acc_off_z), .clamp_o (reg_clamp[2]), .rdata_o (reg_rdata[32*2 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::ImuOffsetW), .Signed(wf_formats_pkg::ImuOffsetSigned), .Reset(wf_formats_pkg::RegResetGyroOffX),
    .Lo(wf_formats_pkg::RegLoGyroOffX), .Hi(wf_formats_pkg::RegHiGyroOffX)
  ) u_reg_gyro_off_x (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrGyroOffX),
    .wdata_i (reg_wdata_q), .q_o (reg_gyro_off_x), .clamp_o (reg_clamp[3]), .rdata_o (reg_rdata[32*3 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::ImuOffsetW), .Signed(wf_formats_pkg::ImuOffsetSigned), .Reset(wf_formats_pkg::RegResetGyroOffY),
    .Lo(wf_formats_pkg::RegLoGyroOffY), .Hi(wf_formats_pkg::RegHiGyroOffY)
  ) u_reg_gyro_off_y (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrGyroOffY),
    .wdata_i (reg_wdata_q), .q_o (reg_gyro_off_y), .clamp_o (reg_clamp[4]), .rdata_o (reg_rdata[32*4 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::ImuOffsetW), .Signed(wf_formats_pkg::ImuOffsetSigned), .Reset(wf_formats_pkg::RegResetGyroOffZ),
    .Lo(wf_formats_pkg::RegLoGyroOffZ), .Hi(wf_formats_pkg::RegHiGyroOffZ)
  ) u_reg_gyro_off_z (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrGyroOffZ),
    .wdata_i (reg_wdata_q), .q_o (reg_gyro_off_z), .clamp_o (reg_clamp[5]), .rdata_o (reg_rdata[32*5 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagScaleW), .Signed(wf_formats_pkg::MagScaleSigned), .Reset(wf_formats_pkg::RegResetMagS00),
    .Lo(wf_formats_pkg::RegLoMagS00), .Hi(wf_formats_pkg::RegHiMagS00)
  ) u_reg_mag_s00 (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagS00),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_s00), .clamp_o (reg_clamp[6]), .rdata_o (reg_rdata[32*6 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagScaleW), .Signed(wf_formats_pkg::MagScaleSigned), .Reset(wf_formats_pkg::RegResetMagS01),
    .Lo(wf_formats_pkg::RegLoMagS01), .Hi(wf_formats_pkg::RegHiMagS01)
  ) u_reg_mag_s01 (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagS01),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_s01), .clamp_o (reg_clamp[7]), .rdata_o (reg_rdata[32*7 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagScaleW), .Signed(wf_formats_pkg::MagScaleSigned), .Reset(wf_formats_pkg::RegResetMagS02),
    .Lo(wf_formats_pkg::RegLoMagS02), .Hi(wf_formats_pkg::RegHiMagS02)
  ) u_reg_mag_s02 (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagS02),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_s02), .clamp_o (reg_clamp[8]), .rdata_o (reg_rdata[32*8 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagScaleW), .Signed(wf_formats_pkg::MagScaleSigned), .Reset(wf_formats_pkg::RegResetMagS10),
    .Lo(wf_formats_pkg::RegLoMagS10), .Hi(wf_formats_pkg::RegHiMagS10)
  ) u_reg_mag_s10 (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagS10),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_s10), .clamp_o (reg_clamp[9]), .rdata_o (reg_rdata[32*9 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagScaleW), .Signed(wf_formats_pkg::MagScaleSigned), .Reset(wf_formats_pkg::RegResetMagS11),
    .Lo(wf_formats_pkg::RegLoMagS11), .Hi(wf_formats_pkg::RegHiMagS11)
  ) u_reg_mag_s11 (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagS11),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_s11), .clamp_o (reg_clamp[10]), .rdata_o (reg_rdata[32*10 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagScaleW), .Signed(wf_formats_pkg::MagScaleSigned), .Reset(wf_formats_pkg::RegResetMagS12),
    .Lo(wf_formats_pkg::RegLoMagS12), .Hi(wf_formats_pkg::RegHiMagS12)
  ) u_reg_mag_s12 (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagS12),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_s12), .clamp_o (reg_clamp[11]), .rdata_o (reg_rdata[32*11 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagScaleW), .Signed(wf_formats_pkg::MagScaleSigned), .Reset(wf_formats_pkg::RegResetMagS20),
    .Lo(wf_formats_pkg::RegLoMagS20), .Hi(wf_formats_pkg::RegHiMagS20)
  ) u_reg_mag_s20 (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagS20),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_s20), .clamp_o (reg_clamp[12]), .rdata_o (reg_rdata[32*12 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagScaleW), .Signed(wf_formats_pkg::MagScaleSigned), .Reset(wf_formats_pkg::RegResetMagS21),
    .Lo(wf_formats_pkg::RegLoMagS21), .Hi(wf_formats_pkg::RegHiMagS21)
  ) u_reg_mag_s21 (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagS21),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_s21), .clamp_o (reg_clamp[13]), .rdata_o (reg_rdata[32*13 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagScaleW), .Signed(wf_formats_pkg::MagScaleSigned), .Reset(wf_formats_pkg::RegResetMagS22),
    .Lo(wf_formats_pkg::RegLoMagS22), .Hi(wf_formats_pkg::RegHiMagS22)
  ) u_reg_mag_s22 (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagS22),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_s22), .clamp_o (reg_clamp[14]), .rdata_o (reg_rdata[32*14 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagOffsetW), .Signed(wf_formats_pkg::MagOffsetSigned), .Reset(wf_formats_pkg::RegResetMagOffX),
    .Lo(wf_formats_pkg::RegLoMagOffX), .Hi(wf_formats_pkg::RegHiMagOffX)
  ) u_reg_mag_off_x (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagOffX),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_off_x), .clamp_o (reg_clamp[15]), .rdata_o (reg_rdata[32*15 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagOffsetW), .Signed(wf_formats_pkg::MagOffsetSigned), .Reset(wf_formats_pkg::RegResetMagOffY),
    .Lo(wf_formats_pkg::RegLoMagOffY), .Hi(wf_formats_pkg::RegHiMagOffY)
  ) u_reg_mag_off_y (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagOffY),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_off_y), .clamp_o (reg_clamp[16]), .rdata_o (reg_rdata[32*16 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::MagOffsetW), .Signed(wf_formats_pkg::MagOffsetSigned), .Reset(wf_formats_pkg::RegResetMagOffZ),
    .Lo(wf_formats_pkg::RegLoMagOffZ), .Hi(wf_formats_pkg::RegHiMagOffZ)
  ) u_reg_mag_off_z (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagOffZ),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_off_z), .clamp_o (reg_clamp[17]), .rdata_o (reg_rdata[32*17 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::GyroScaleW), .Signed(wf_formats_pkg::GyroScaleSigned), .Reset(wf_formats_pkg::RegResetGyroScaleR),
    .Lo(wf_formats_pkg::RegLoGyroScaleR), .Hi(wf_formats_pkg::RegHiGyroScaleR)
  ) u_reg_gyro_scale_r (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrGyroScaleR),
    .wdata_i (reg_wdata_q), .q_o (reg_gyro_scale_r), .clamp_o (reg_clamp[18]), .rdata_o (reg_rdata[32*18 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::ImuCalW), .Signed(wf_formats_pkg::ImuCalSigned), .Reset(wf_formats_pkg::RegResetGyroRange),
    .Lo(wf_formats_pkg::RegLoGyroRange), .Hi(wf_formats_pkg::RegHiGyroRange)
  ) u_reg_gyro_range (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrGyroRange),
    .wdata_i (reg_wdata_q), .q_o (reg_gyro_range), .clamp_o (reg_clamp[19]), .rdata_o (reg_rdata[32*19 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::GainDtW), .Signed(wf_formats_pkg::GainDtSigned), .Reset(wf_formats_pkg::RegResetGain),
    .Lo(wf_formats_pkg::RegLoGain), .Hi(wf_formats_pkg::RegHiGain)
  ) u_reg_gain (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrGain),
    .wdata_i (reg_wdata_q), .q_o (reg_gain), .clamp_o (reg_clamp[20]), .rdata_o (reg_rdata[32*20 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::GainDtW), .Signed(wf_formats_pkg::GainDtSigned), .Reset(wf_formats_pkg::RegResetGainInit),
    .Lo(wf_formats_pkg::RegLoGainInit), .Hi(wf_formats_pkg::RegHiGainInit)
  ) u_reg_gain_init (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrGainInit),
    .wdata_i (reg_wdata_q), .q_o (reg_gain_init), .clamp_o (reg_clamp[21]), .rdata_o (reg_rdata[32*21 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::GainDtW), .Signed(wf_formats_pkg::GainDtSigned), .Reset(wf_formats_pkg::RegResetGainStep),
    .Lo(wf_formats_pkg::RegLoGainStep), .Hi(wf_formats_pkg::RegHiGainStep)
  ) u_reg_gain_step (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrGainStep),
    .wdata_i (reg_wdata_q), .q_o (reg_gain_step), .clamp_o (reg_clamp[22]), .rdata_o (reg_rdata[32*22 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::ThresholdW), .Signed(wf_formats_pkg::ThresholdSigned), .Reset(wf_formats_pkg::RegResetAccReject),
    .Lo(wf_formats_pkg::RegLoAccReject), .Hi(wf_formats_pkg::RegHiAccReject)
  ) u_reg_acc_reject (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrAccReject),
    .wdata_i (reg_wdata_q), .q_o (reg_acc_reject), .clamp_o (reg_clamp[23]), .rdata_o (reg_rdata[32*23 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::ThresholdW), .Signed(wf_formats_pkg::ThresholdSigned), .Reset(wf_formats_pkg::RegResetMagReject),
    .Lo(wf_formats_pkg::RegLoMagReject), .Hi(wf_formats_pkg::RegHiMagReject)
  ) u_reg_mag_reject (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagReject),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_reject), .clamp_o (reg_clamp[24]), .rdata_o (reg_rdata[32*24 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::Count16W), .Signed(wf_formats_pkg::Count16Signed), .Reset(wf_formats_pkg::RegResetRecoveryPeriod),
    .Lo(wf_formats_pkg::RegLoRecoveryPeriod), .Hi(wf_formats_pkg::RegHiRecoveryPeriod)
  ) u_reg_recovery_period (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrRecoveryPeriod),
    .wdata_i (reg_wdata_q), .q_o (reg_recovery_period), .clamp_o (reg_clamp[25]), .rdata_o (reg_rdata[32*25 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::SelectW), .Signed(wf_formats_pkg::SelectSigned), .Reset(wf_formats_pkg::RegResetSqualMin),
    .Lo(wf_formats_pkg::RegLoSqualMin), .Hi(wf_formats_pkg::RegHiSqualMin)
  ) u_reg_squal_min (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrSqualMin),
    .wdata_i (reg_wdata_q), .q_o (reg_squal_min), .clamp_o (reg_clamp[26]), .rdata_o (reg_rdata[32*26 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::SelectW), .Signed(wf_formats_pkg::SelectSigned), .Reset(wf_formats_pkg::RegResetCamMask),
    .Lo(wf_formats_pkg::RegLoCamMask), .Hi(wf_formats_pkg::RegHiCamMask)
  ) u_reg_cam_mask (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrCamMask),
    .wdata_i (reg_wdata_q), .q_o (reg_cam_mask), .clamp_o (reg_clamp[27]), .rdata_o (reg_rdata[32*27 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::SelectW), .Signed(wf_formats_pkg::SelectSigned), .Reset(wf_formats_pkg::RegResetHeadingAxis),
    .Lo(wf_formats_pkg::RegLoHeadingAxis), .Hi(wf_formats_pkg::RegHiHeadingAxis)
  ) u_reg_heading_axis (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrHeadingAxis),
    .wdata_i (reg_wdata_q), .q_o (reg_heading_axis), .clamp_o (reg_clamp[28]), .rdata_o (reg_rdata[32*28 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::SelectW), .Signed(wf_formats_pkg::SelectSigned), .Reset(wf_formats_pkg::RegResetDirSource),
    .Lo(wf_formats_pkg::RegLoDirSource), .Hi(wf_formats_pkg::RegHiDirSource)
  ) u_reg_dir_source (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrDirSource),
    .wdata_i (reg_wdata_q), .q_o (reg_dir_source), .clamp_o (reg_clamp[29]), .rdata_o (reg_rdata[32*29 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::SelectW), .Signed(wf_formats_pkg::SelectSigned), .Reset(wf_formats_pkg::RegResetFuseEnable),
    .Lo(wf_formats_pkg::RegLoFuseEnable), .Hi(wf_formats_pkg::RegHiFuseEnable)
  ) u_reg_fuse_enable (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrFuseEnable),
    .wdata_i (reg_wdata_q), .q_o (reg_fuse_enable), .clamp_o (reg_clamp[30]), .rdata_o (reg_rdata[32*30 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::DxCoefW), .Signed(wf_formats_pkg::DxCoefSigned), .Reset(wf_formats_pkg::RegResetDxCoefR),
    .Lo(wf_formats_pkg::RegLoDxCoefR), .Hi(wf_formats_pkg::RegHiDxCoefR)
  ) u_reg_dx_coef_r (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrDxCoefR),
    .wdata_i (reg_wdata_q), .q_o (reg_dx_coef_r), .clamp_o (reg_clamp[31]), .rdata_o (reg_rdata[32*31 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::AlphaW), .Signed(wf_formats_pkg::AlphaSigned), .Reset(wf_formats_pkg::RegResetAlphaMin),
    .Lo(wf_formats_pkg::RegLoAlphaMin), .Hi(wf_formats_pkg::RegHiAlphaMin)
  ) u_reg_alpha_min (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrAlphaMin),
    .wdata_i (reg_wdata_q), .q_o (reg_alpha_min), .clamp_o (reg_clamp[32]), .rdata_o (reg_rdata[32*32 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::AlphaW), .Signed(wf_formats_pkg::AlphaSigned), .Reset(wf_formats_pkg::RegResetAlphaMax),
    .Lo(wf_formats_pkg::RegLoAlphaMax), .Hi(wf_formats_pkg::RegHiAlphaMax)
  ) u_reg_alpha_max (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrAlphaMax),
    .wdata_i (reg_wdata_q), .q_o (reg_alpha_max), .clamp_o (reg_clamp[33]), .rdata_o (reg_rdata[32*33 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::AlphaSlopeW), .Signed(wf_formats_pkg::AlphaSlopeSigned), .Reset(wf_formats_pkg::RegResetAlphaSlopeR),
    .Lo(wf_formats_pkg::RegLoAlphaSlopeR), .Hi(wf_formats_pkg::RegHiAlphaSlopeR)
  ) u_reg_alpha_slope_r (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrAlphaSlopeR),
    .wdata_i (reg_wdata_q), .q_o (reg_alpha_slope_r), .clamp_o (reg_clamp[34]), .rdata_o (reg_rdata[32*34 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::FixPosW), .Signed(wf_formats_pkg::FixPosSigned), .Reset(wf_formats_pkg::RegResetStartX),
    .Lo(wf_formats_pkg::RegLoStartX), .Hi(wf_formats_pkg::RegHiStartX)
  ) u_reg_start_x (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrStartX),
    .wdata_i (reg_wdata_q), .q_o (reg_start_x), .clamp_o (reg_clamp[35]), .rdata_o (reg_rdata[32*35 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::FixPosW), .Signed(wf_formats_pkg::FixPosSigned), .Reset(wf_formats_pkg::RegResetStartY),
    .Lo(wf_formats_pkg::RegLoStartY), .Hi(wf_formats_pkg::RegHiStartY)
  ) u_reg_start_y (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrStartY),
    .wdata_i (reg_wdata_q), .q_o (reg_start_y), .clamp_o (reg_clamp[36]), .rdata_o (reg_rdata[32*36 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::FixPosW), .Signed(wf_formats_pkg::FixPosSigned), .Reset(wf_formats_pkg::RegResetStartZ),
    .Lo(wf_formats_pkg::RegLoStartZ), .Hi(wf_formats_pkg::RegHiStartZ)
  ) u_reg_start_z (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrStartZ),
    .wdata_i (reg_wdata_q), .q_o (reg_start_z), .clamp_o (reg_clamp[37]), .rdata_o (reg_rdata[32*37 +: 32])
  );
  wf_reg #(
    .W(wf_formats_pkg::Count16W), .Signed(wf_formats_pkg::Count16Signed), .Reset(wf_formats_pkg::RegResetMagClip),
    .Lo(wf_formats_pkg::RegLoMagClip), .Hi(wf_formats_pkg::RegHiMagClip)
  ) u_reg_mag_clip (
    .clk_i, .rst_ni, .we_i (reg_wr_q && reg_waddr_q == wf_formats_pkg::RegAddrMagClip),
    .wdata_i (reg_wdata_q), .q_o (reg_mag_clip), .clamp_o (reg_clamp[38]), .rdata_o (reg_rdata[32*38 +: 32])
  );
  // END register file
  logic [wf_formats_pkg::SelectW-1:0] status_q, status_d;
  // A continuous assignment, not an always_comb that clears and then sets the value: wf_chip's control
  // block reads it, and Icarus 11 never finished the first register read-back (docs/chip-pins.md).
  assign reg_rdata_o = (reg_addr_i < StatusAddr) ? reg_rdata[32*reg_addr_i[$clog2(NumRegs)-1:0] +: 32]
                     : (reg_addr_i == StatusAddr) ? 32'(status_q) : '0;

  // ---- input record, latched at the handshake ----------------------------------------------------
  // Vectors are flat: element k of an N x W vector at [W*k +: W] (x, y, z order).
  logic [3*wf_formats_pkg::ImuRawW-1:0]        acc_q, gyro_q, mag_q;
  logic [NumCams*wf_formats_pkg::CamCountW-1:0] dx_q;
  logic [NumCams*wf_formats_pkg::SqualW-1:0]    squal_q;
  logic                                        fix_valid_q;
  logic [3*wf_formats_pkg::FixPosW-1:0]        fix_pos_q;
  logic [3*wf_formats_pkg::FixMomentW-1:0]     fix_mom_q;
  logic accept;
  assign in_ready_o = (state_q == StIdle);
  assign accept     = in_valid_i && in_ready_o;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      acc_q       <= '0;
      gyro_q      <= '0;
      mag_q       <= '0;
      dx_q        <= '0;
      squal_q     <= '0;
      fix_valid_q <= 1'b0;
      fix_pos_q   <= '0;
      fix_mom_q   <= '0;
    end else if (accept) begin
      acc_q       <= {accel_z_i, accel_y_i, accel_x_i};
      gyro_q      <= {gyro_z_i, gyro_y_i, gyro_x_i};
      mag_q       <= {mag_z_i, mag_y_i, mag_x_i};
      dx_q        <= {cam3_dx_i, cam2_dx_i, cam1_dx_i, cam0_dx_i};
      squal_q     <= {cam3_squal_i, cam2_squal_i, cam1_squal_i, cam0_squal_i};
      fix_valid_q <= fix_valid_i;
      fix_pos_q   <= {fix_pz_i, fix_py_i, fix_px_i};
      fix_mom_q   <= {fix_mz_i, fix_my_i, fix_mx_i};
    end
  end

  // dy is carried by the record but not used by the datapath (model/record/chip_record.hpp).
  // CamMask is clamped to the camera count and FuseEnable to 0 .. 2, so their upper bits are zero.
  logic unused_bits;
  assign unused_bits = ^{cam0_dy_i, cam1_dy_i, cam2_dy_i, cam3_dy_i, reg_cam_mask[wf_formats_pkg::SelectW-1:NumCams],
                        reg_fuse_enable[wf_formats_pkg::SelectW-1:2]};

  // ---- shared multiplier ---------------------------------------------------------------------------
  logic signed [MulW-1:0]   mul_a, mul_b;
  logic signed [2*MulW-1:0] mul_p;
  logic signed [MulW-1:0]   calib_a, calib_b, ahrs_a, ahrs_b, head_a, head_b, flow_a, flow_b, fus_a, fus_b;
  wf_mul #(.MulW(MulW)) u_mul (.a_i (mul_a), .b_i (mul_b), .p_o (mul_p));
  always_comb begin
    case (state_q)
      StCalib:  begin mul_a = calib_a; mul_b = calib_b; end
      StAhrs:   begin mul_a = ahrs_a;  mul_b = ahrs_b;  end
      StHead:   begin mul_a = head_a;  mul_b = head_b;  end
      StFlow:   begin mul_a = flow_a;  mul_b = flow_b;  end
      StFusion: begin mul_a = fus_a;   mul_b = fus_b;   end
      default:  begin mul_a = '0;      mul_b = '0;      end
    endcase
  end

  // ---- blocks --------------------------------------------------------------------------------------
  // One start pulse per block, from the sequencer state.
  logic calib_go, ahrs_go, head_go, flow_go, fusion_go;
  assign calib_go  = (state_q == StCalibGo);
  assign ahrs_go   = (state_q == StAhrsGo);
  assign head_go   = (state_q == StHeadGo);
  assign flow_go   = (state_q == StFlowGo);
  assign fusion_go = (state_q == StFusionGo);

  // Block state reset: after chip reset, and when a CtrlAddr write is applied (the cycle after it was
  // taken in StIdle: the blocks with state are idle then, the first block to run, wf_calib, has none).
  logic init;
  assign init = (state_q == StInit) || ctrl_init;

  logic calib_done, calib_sat;
  logic [3*wf_formats_pkg::ImuCalW-1:0] cal_acc, cal_gyro;
  logic [3*wf_formats_pkg::MagCalW-1:0] cal_mag;
  wf_calib #(
    .RawW(wf_formats_pkg::ImuRawW), .OffW(wf_formats_pkg::ImuOffsetW), .OffF(wf_formats_pkg::ImuOffsetF),
    .CalW(wf_formats_pkg::ImuCalW), .CalF(wf_formats_pkg::ImuCalF),
      .CalQuant(wf_formats_pkg::ImuCalQuant), .CalOvf(wf_formats_pkg::ImuCalOvf),
    .SW(wf_formats_pkg::MagScaleW), .SF(wf_formats_pkg::MagScaleF),
    .BW(wf_formats_pkg::MagOffsetW), .BF(wf_formats_pkg::MagOffsetF),
    .MagW(wf_formats_pkg::MagCalW), .MagF(wf_formats_pkg::MagCalF),
      .MagQuant(wf_formats_pkg::MagCalQuant), .MagOvf(wf_formats_pkg::MagCalOvf),
    .ClipW(wf_formats_pkg::Count16W), .MulW(MulW)
  ) u_calib (
    .clk_i, .rst_ni,
    .start_i    (calib_go),
    .acc_i      (acc_q),
    .gyro_i     (gyro_q),
    .mag_i      (mag_q),
    .acc_off_i  ({reg_acc_off_z, reg_acc_off_y, reg_acc_off_x}),
    .gyro_off_i ({reg_gyro_off_z, reg_gyro_off_y, reg_gyro_off_x}),
    .mag_s_i    ({reg_mag_s22, reg_mag_s21, reg_mag_s20, reg_mag_s12, reg_mag_s11, reg_mag_s10,
                  reg_mag_s02, reg_mag_s01, reg_mag_s00}),
    .mag_b_i    ({reg_mag_off_z, reg_mag_off_y, reg_mag_off_x}),
    .mag_clip_i (reg_mag_clip),
    .acc_o      (cal_acc),
    .gyro_o     (cal_gyro),
    .mag_o      (cal_mag),
    .sat_o      (calib_sat),
    .done_o     (calib_done),
    .mul_a_o    (calib_a),
    .mul_b_o    (calib_b),
    .mul_p_i    (mul_p)
  );

  logic ahrs_done, ahrs_sat, ahrs_zero, ahrs_restart;
  logic [4*wf_formats_pkg::QuatW-1:0] quat;
  logic [5:0] ahrs_flags;
  wf_ahrs #(
    .CalW(wf_formats_pkg::ImuCalW), .CalF(wf_formats_pkg::ImuCalF),
    .MagW(wf_formats_pkg::MagCalW), .MagF(wf_formats_pkg::MagCalF),
    .UnitW(wf_formats_pkg::UnitW), .UnitF(wf_formats_pkg::UnitF),
      .UnitQuant(wf_formats_pkg::UnitQuant), .UnitOvf(wf_formats_pkg::UnitOvf),
    .GmW(wf_formats_pkg::CrossGMW), .GmF(wf_formats_pkg::CrossGMF),
      .GmQuant(wf_formats_pkg::CrossGMQuant), .GmOvf(wf_formats_pkg::CrossGMOvf),
    .ThW(wf_formats_pkg::HalfAngleW), .ThF(wf_formats_pkg::HalfAngleF),
      .ThQuant(wf_formats_pkg::HalfAngleQuant), .ThOvf(wf_formats_pkg::HalfAngleOvf),
    .QuatW(wf_formats_pkg::QuatW), .QuatF(wf_formats_pkg::QuatF),
      .QuatQuant(wf_formats_pkg::QuatQuant), .QuatOvf(wf_formats_pkg::QuatOvf),
    .GainW(wf_formats_pkg::GainDtW), .GainF(wf_formats_pkg::GainDtF),
      .GainQuant(wf_formats_pkg::GainDtQuant), .GainOvf(wf_formats_pkg::GainDtOvf),
    .ThrW(wf_formats_pkg::ThresholdW), .ThrF(wf_formats_pkg::ThresholdF),
    .GScaleW(wf_formats_pkg::GyroScaleW), .GScaleF(wf_formats_pkg::GyroScaleF),
    .PeriodW(wf_formats_pkg::Count16W),
    .MulW(MulW)
  ) u_ahrs (
    .clk_i, .rst_ni,
    .init_i       (init),
    .start_i      (ahrs_go),
    .gyro_i       (cal_gyro),
    .acc_i        (cal_acc),
    .mag_i        (cal_mag),
    .gyro_scale_i (reg_gyro_scale_r),
    .gyro_range_i (reg_gyro_range),
    .gain_i       (reg_gain),
    .gain_init_i  (reg_gain_init),
    .gain_step_i  (reg_gain_step),
    .acc_reject_i (reg_acc_reject),
    .mag_reject_i (reg_mag_reject),
    .period_i     (reg_recovery_period),
    .q_o          (quat),
    .flags_o      (ahrs_flags),
    .sat_o        (ahrs_sat),
    .zero_o       (ahrs_zero),
    .restart_o    (ahrs_restart),
    .done_o       (ahrs_done),
    .mul_a_o      (ahrs_a),
    .mul_b_o      (ahrs_b),
    .mul_p_i      (mul_p)
  );

  logic head_done, head_sat;
  logic [3*wf_formats_pkg::HeadingW-1:0] heading;
  logic [1:0] axis;
  assign axis = (reg_heading_axis >= wf_formats_pkg::SelectW'(2)) ? 2'd2 : reg_heading_axis[1:0];
  wf_heading #(
    .QuatW(wf_formats_pkg::QuatW), .QuatF(wf_formats_pkg::QuatF),
    .HeadW(wf_formats_pkg::HeadingW), .HeadF(wf_formats_pkg::HeadingF),
      .HeadQuant(wf_formats_pkg::HeadingQuant), .HeadOvf(wf_formats_pkg::HeadingOvf),
    .MulW(MulW)
  ) u_heading (
    .clk_i, .rst_ni,
    .start_i (head_go),
    .q_i     (quat),
    .axis_i  (axis),
    .h_o     (heading),
    .sat_o   (head_sat),
    .done_o  (head_done),
    .mul_a_o (head_a),
    .mul_b_o (head_b),
    .mul_p_i (mul_p)
  );

  logic flow_done, flow_sat;
  logic signed [wf_formats_pkg::DmxW-1:0]  d_mx;
  logic signed [wf_formats_pkg::DistW-1:0] dist_val;
  wf_flow_accum #(
    .NumCams(NumCams), .CountW(wf_formats_pkg::CamCountW), .SqualW(wf_formats_pkg::SqualW),
    .SumW(wf_formats_pkg::CountSumW), .CoefW(wf_formats_pkg::DxCoefW), .CoefF(wf_formats_pkg::DxCoefF),
    .RecipW(wf_formats_pkg::RecipW), .RecipF(wf_formats_pkg::RecipF),
    .MeanW(wf_formats_pkg::CountMeanW), .MeanF(wf_formats_pkg::CountMeanF),
      .MeanQuant(wf_formats_pkg::CountMeanQuant), .MeanOvf(wf_formats_pkg::CountMeanOvf),
    .DmxW(wf_formats_pkg::DmxW), .DmxF(wf_formats_pkg::DmxF),
      .DmxQuant(wf_formats_pkg::DmxQuant), .DmxOvf(wf_formats_pkg::DmxOvf),
    .DistW(wf_formats_pkg::DistW), .DistF(wf_formats_pkg::DistF),
      .DistQuant(wf_formats_pkg::DistQuant), .DistOvf(wf_formats_pkg::DistOvf),
    .MulW(MulW)
  ) u_flow (
    .clk_i, .rst_ni,
    .init_i      (init),
    .start_i     (flow_go),
    .dx_i        (dx_q),
    .squal_i     (squal_q),
    .squal_min_i (reg_squal_min),
    .cam_mask_i  (reg_cam_mask[NumCams-1:0]),
    .dx_coef_i   (reg_dx_coef_r),
    .d_mx_o      (d_mx),
    .dist_o      (dist_val),
    .sat_o       (flow_sat),
    .done_o      (flow_done),
    .mul_a_o     (flow_a),
    .mul_b_o     (flow_b),
    .mul_p_i     (mul_p)
  );

  logic fus_done, fus_sat, fus_zero, fix_used, have_dir;
  logic [3*wf_formats_pkg::PosW-1:0] pos;
  logic signed [wf_formats_pkg::AlphaW-1:0]    alpha;
  wf_fusion #(
    .DmxW(wf_formats_pkg::DmxW), .DmxF(wf_formats_pkg::DmxF),
    .UnitW(wf_formats_pkg::UnitW), .UnitF(wf_formats_pkg::UnitF),
    .PosW(wf_formats_pkg::PosW), .PosF(wf_formats_pkg::PosF),
      .PosQuant(wf_formats_pkg::PosQuant), .PosOvf(wf_formats_pkg::PosOvf),
    .FixW(wf_formats_pkg::FixPosW), .FixF(wf_formats_pkg::FixPosF), .MomW(wf_formats_pkg::FixMomentW),
    .AlphaW(wf_formats_pkg::AlphaW), .AlphaF(wf_formats_pkg::AlphaF),
      .AlphaQuant(wf_formats_pkg::AlphaQuant), .AlphaOvf(wf_formats_pkg::AlphaOvf),
    .SlopeW(wf_formats_pkg::AlphaSlopeW), .SlopeF(wf_formats_pkg::AlphaSlopeF),
    .InnovW(wf_formats_pkg::InnovW), .InnovF(wf_formats_pkg::InnovF),
      .InnovQuant(wf_formats_pkg::InnovQuant), .InnovOvf(wf_formats_pkg::InnovOvf),
    .UnitQuant(wf_formats_pkg::UnitQuant), .UnitOvf(wf_formats_pkg::UnitOvf), .MulW(MulW)
  ) u_fusion (
    .clk_i, .rst_ni,
    .init_i        (init),
    .start_i       (fusion_go),
    .d_mx_i        (d_mx),
    .heading_i     (heading),
    .fix_valid_i   (fix_valid_q),
    .fix_pos_i     (fix_pos_q),
    .fix_mom_i     (fix_mom_q),
    .dir_source_i  (reg_dir_source != '0),
    .fuse_mode_i   (reg_fuse_enable[1:0]),   // clamped to 0 .. 2
    .alpha_min_i   (reg_alpha_min),
    .alpha_max_i   (reg_alpha_max),
    .alpha_slope_i (reg_alpha_slope_r),
    .start_pos_i   ({reg_start_z, reg_start_y, reg_start_x}),
    .pos_o         (pos),
    .alpha_o       (alpha),
    .fix_used_o    (fix_used),
    .have_dir_o    (have_dir),
    .sat_o         (fus_sat),
    .zero_o        (fus_zero),
    .done_o        (fus_done),
    .mul_a_o       (fus_a),
    .mul_b_o       (fus_b),
    .mul_p_i       (mul_p)
  );

  // ---- sequencing and sticky status ------------------------------------------------------------------
  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_state
    state_e state_d_c;
    logic [wf_formats_pkg::SelectW-1:0] status_d_c;
    state_d_c  = state_q;
    status_d_c = status_q;
    case (state_q)
      StInit:     state_d_c = StIdle;
      StIdle:     if (accept) state_d_c = StCalibGo;
      StCalibGo:  state_d_c = StCalib;
      StCalib:    if (calib_done) state_d_c = StAhrsGo;
      StAhrsGo:   state_d_c = StAhrs;
      StAhrs:     if (ahrs_done) state_d_c = StHeadGo;
      StHeadGo:   state_d_c = StHead;
      StHead:     if (head_done) state_d_c = StFlowGo;
      StFlowGo:   state_d_c = StFlow;
      StFlow:     if (flow_done) state_d_c = StFusionGo;
      StFusionGo: state_d_c = StFusion;
      StFusion: begin
        if (fus_done) begin
          state_d_c = StOut;
        end
      end
      StOut:      if (out_ready_i) state_d_c = StIdle;
      default:    state_d_c = StIdle;
    endcase
    // Flags of calib .. flow_accum, final once the fusion starts.
    if (fusion_go) begin
      status_d_c[wf_formats_pkg::StickySatCalib]    = status_q[wf_formats_pkg::StickySatCalib] | calib_sat;
      status_d_c[wf_formats_pkg::StickySatAhrs]     = status_q[wf_formats_pkg::StickySatAhrs] | ahrs_sat;
      status_d_c[wf_formats_pkg::StickySatHeading]  = status_q[wf_formats_pkg::StickySatHeading] | head_sat;
      status_d_c[wf_formats_pkg::StickySatFlow]     = status_q[wf_formats_pkg::StickySatFlow] | flow_sat;
      status_d_c[wf_formats_pkg::StickyGyroRestart] = status_q[wf_formats_pkg::StickyGyroRestart] | ahrs_restart;
      status_d_c[wf_formats_pkg::StickyZeroNorm]    = status_q[wf_formats_pkg::StickyZeroNorm] | ahrs_zero;
    end
    // The fusion's flags are registered at its last step: shown in StOut (status_out), absorbed here.
    if (state_q == StOut && state_d_c == StIdle) begin
      status_d_c = status_out;
    end
    if (reg_wr_q && reg_waddr_q < StatusAddr && (|reg_clamp)) begin
      status_d_c[wf_formats_pkg::StickyRegClamp] = 1'b1;
    end
    if (status_clear) begin
      status_d_c = '0;
    end
    state_d  = state_d_c;
    status_d = status_d_c;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q  <= StInit;
      status_q <= '0;
    end else begin
      state_q  <= state_d;
      status_q <= status_d;
    end
  end

  // ---- output record ----------------------------------------------------------------------------------
  logic [wf_formats_pkg::SelectW-1:0] status_out, flags_out;
  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_out
    logic [wf_formats_pkg::SelectW-1:0] status_out_c;
    logic [wf_formats_pkg::SelectW-1:0] flags_out_c;
    status_out_c = status_q;
    status_out_c[wf_formats_pkg::StickySatFusion] = status_q[wf_formats_pkg::StickySatFusion] | fus_sat;
    status_out_c[wf_formats_pkg::StickyZeroNorm]  = status_q[wf_formats_pkg::StickyZeroNorm] | fus_zero;
    flags_out_c = wf_formats_pkg::SelectW'(ahrs_flags);
    flags_out_c[wf_formats_pkg::LiveFixUsed]       = fix_used;
    flags_out_c[wf_formats_pkg::LiveHaveDirection] = have_dir;
    status_out = status_out_c;
    flags_out  = flags_out_c;
  end

  assign out_valid_o = (state_q == StOut);
  assign q_w_o    = quat[wf_formats_pkg::QuatW*0 +: wf_formats_pkg::QuatW];
  assign q_x_o    = quat[wf_formats_pkg::QuatW*1 +: wf_formats_pkg::QuatW];
  assign q_y_o    = quat[wf_formats_pkg::QuatW*2 +: wf_formats_pkg::QuatW];
  assign q_z_o    = quat[wf_formats_pkg::QuatW*3 +: wf_formats_pkg::QuatW];
  assign h_x_o    = heading[wf_formats_pkg::HeadingW*0 +: wf_formats_pkg::HeadingW];
  assign h_y_o    = heading[wf_formats_pkg::HeadingW*1 +: wf_formats_pkg::HeadingW];
  assign h_z_o    = heading[wf_formats_pkg::HeadingW*2 +: wf_formats_pkg::HeadingW];
  assign d_mx_o   = d_mx;
  assign dist_o   = dist_val;
  assign p_x_o    = pos[wf_formats_pkg::PosW*0 +: wf_formats_pkg::PosW];
  assign p_y_o    = pos[wf_formats_pkg::PosW*1 +: wf_formats_pkg::PosW];
  assign p_z_o    = pos[wf_formats_pkg::PosW*2 +: wf_formats_pkg::PosW];
  assign alpha_o  = alpha;
  assign status_o = status_out;
  assign flags_o  = flags_out;
endmodule
