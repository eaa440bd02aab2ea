// wf_top: the capsule datapath chip (docs/rtl.md). Register interface for the settings, a valid/ready
// input stream of chip I/O records (one port per record field, model/formats/fields.def), a valid/ready
// output stream, sticky status bits. Blocks run one after another on one shared multiplier:
//   calib -> ahrs -> heading -> flow_accum -> fusion   (the model's order, model/datapath/datapath.cpp)
// Register map (rtl/wf_regs.sv, the register block): addresses 0 .. RegCount-1 are the settings
// (registers.def order, clamped on write, sticky RegClamp); RegCount reads the sticky status and a write
// clears it; RegCount+1 (write) resets the block states (model Datapath::reset_state). Writes are
// accepted while the datapath is idle (reg_ready_o), so a write always takes effect from the next sample,
// as in the model. Other addresses set reg_err_o.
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
  localparam int NumCams   = 4;
  // Shared multiplier width: derived from the formats (model/formats/mul_width.hpp, the widest operand).
  localparam int MulW      = wf_formats_pkg::MulW;

  // ---- control --------------------------------------------------------------------------------
  // Each block after the first starts in its predecessor's last step (done_o) and runs from the next
  // cycle, when the predecessor's results are registered: no cycle between blocks. wf_calib starts one
  // cycle after the handshake (StCalibGo), so that a setting written in the handshake cycle (applied one
  // edge later, rtl/wf_regs.sv) reaches its first step, as before.
  localparam int StateW = 4;
  typedef enum logic [StateW-1:0] {
    StInit, StIdle, StCalibGo, StCalib, StAhrs, StHead, StFlow, StFusion, StOut
  } state_e;
  state_e state_q, state_d;

  // ---- register block ------------------------------------------------------------------------------
  logic idle, status_clear, ctrl_take, reg_clamp;
  assign idle = (state_q == StIdle);
  logic [wf_formats_pkg::SelectW-1:0] status_q, status_d;
  // BEGIN setting wires (generated by rtl/tools/gen_top_regs.py from model/formats/registers.def)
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
  logic [wf_formats_pkg::GyroScaleW-1:0] reg_gyro_scale_x;
  logic [wf_formats_pkg::GyroScaleW-1:0] reg_gyro_scale_y;
  logic [wf_formats_pkg::GyroScaleW-1:0] reg_gyro_scale_z;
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
  // END setting wires
  wf_regs u_regs (
    .clk_i, .rst_ni,
    .idle_i         (idle),
    .req_i          (reg_req_i),
    .we_i           (reg_we_i),
    .addr_i         (reg_addr_i),
    .wdata_i        (reg_wdata_i),
    .ready_o        (reg_ready_o),
    .rdata_o        (reg_rdata_o),
    .err_o          (reg_err_o),
    .status_i       (status_q),
    .status_clear_o (status_clear),
    .ctrl_take_o    (ctrl_take),
    .clamp_o        (reg_clamp),
    // BEGIN setting connections (generated by rtl/tools/gen_top_regs.py from model/formats/registers.def)
    .acc_off_x_o           (reg_acc_off_x),
    .acc_off_y_o           (reg_acc_off_y),
    .acc_off_z_o           (reg_acc_off_z),
    .gyro_off_x_o          (reg_gyro_off_x),
    .gyro_off_y_o          (reg_gyro_off_y),
    .gyro_off_z_o          (reg_gyro_off_z),
    .mag_s00_o             (reg_mag_s00),
    .mag_s01_o             (reg_mag_s01),
    .mag_s02_o             (reg_mag_s02),
    .mag_s10_o             (reg_mag_s10),
    .mag_s11_o             (reg_mag_s11),
    .mag_s12_o             (reg_mag_s12),
    .mag_s20_o             (reg_mag_s20),
    .mag_s21_o             (reg_mag_s21),
    .mag_s22_o             (reg_mag_s22),
    .mag_off_x_o           (reg_mag_off_x),
    .mag_off_y_o           (reg_mag_off_y),
    .mag_off_z_o           (reg_mag_off_z),
    .gyro_scale_x_o        (reg_gyro_scale_x),
    .gyro_scale_y_o        (reg_gyro_scale_y),
    .gyro_scale_z_o        (reg_gyro_scale_z),
    .gyro_range_o          (reg_gyro_range),
    .gain_o                (reg_gain),
    .gain_init_o           (reg_gain_init),
    .gain_step_o           (reg_gain_step),
    .acc_reject_o          (reg_acc_reject),
    .mag_reject_o          (reg_mag_reject),
    .recovery_period_o     (reg_recovery_period),
    .squal_min_o           (reg_squal_min),
    .cam_mask_o            (reg_cam_mask),
    .heading_axis_o        (reg_heading_axis),
    .dir_source_o          (reg_dir_source),
    .fuse_enable_o         (reg_fuse_enable),
    .dx_coef_r_o           (reg_dx_coef_r),
    .alpha_min_o           (reg_alpha_min),
    .alpha_max_o           (reg_alpha_max),
    .alpha_slope_r_o       (reg_alpha_slope_r),
    .start_x_o             (reg_start_x),
    .start_y_o             (reg_start_y),
    .start_z_o             (reg_start_z),
    .mag_clip_o            (reg_mag_clip)
    // END setting connections
  );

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

  // No reset value: the blocks read the record only after a handshake wrote it (docs/rtl.md, "Flops
  // without reset").
  always_ff @(posedge clk_i) begin
    if (accept) begin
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
  // One start pulse per block: wf_calib's from the sequencer state, every other block's from its
  // predecessor's done_o (the block's start cycle is the predecessor's last step).
  logic calib_go, ahrs_go, head_go, flow_go, fusion_go;
  logic calib_done, ahrs_done, head_done, flow_done;
  assign calib_go  = (state_q == StCalibGo);
  assign ahrs_go   = (state_q == StCalib) && calib_done;
  assign head_go   = (state_q == StAhrs) && ahrs_done;
  assign flow_go   = (state_q == StHead) && head_done;
  assign fusion_go = (state_q == StFlow) && flow_done;

  // Block state reset: in StInit, the first cycle after chip reset, and when a CtrlAddr write is applied
  // (the cycle after it was taken in StIdle: the blocks with state are idle then, the first block to
  // run, wf_calib, has none). One registered copy per block, set by the chip reset and loaded with the
  // write being taken, so it is high in exactly those cycles: the strobe reaches every no-reset flop's
  // input multiplexer of its block (a few hundred per block), and one gate driving all of them was the
  // chip's critical path (docs/silicon.md). Separate instances, so that synthesis does not merge them.
  logic init_ahrs, init_flow, init_fusion;
  wf_dff #(.W(1), .RstVal(1'b1)) u_init_ahrs   (.clk_i, .rst_ni, .d_i (ctrl_take), .q_o (init_ahrs));
  wf_dff #(.W(1), .RstVal(1'b1)) u_init_flow   (.clk_i, .rst_ni, .d_i (ctrl_take), .q_o (init_flow));
  wf_dff #(.W(1), .RstVal(1'b1)) u_init_fusion (.clk_i, .rst_ni, .d_i (ctrl_take), .q_o (init_fusion));

  logic calib_sat;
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

  logic ahrs_sat, ahrs_zero, ahrs_restart;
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
    .init_i       (init_ahrs),
    .start_i      (ahrs_go),
    .gyro_i       (cal_gyro),
    .acc_i        (cal_acc),
    .mag_i        (cal_mag),
    .gyro_scale_i ({reg_gyro_scale_z, reg_gyro_scale_y, reg_gyro_scale_x}),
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
    .done_o  (head_done),
    .mul_a_o (head_a),
    .mul_b_o (head_b),
    .mul_p_i (mul_p)
  );

  logic flow_sat;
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
    .init_i      (init_flow),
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
    .init_i        (init_fusion),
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
  // Two processes: p_state is the next state and status from flops only; p_hs applies the stream
  // handshakes (in_valid_i, out_ready_i) last. Verilator re-evaluates every process that reads a
  // top-level input on each eval(), so the blocks' done decodes and the register block's clamp flags
  // stay out of that (docs/rtl.md, "Co-simulation speed"). No register write is applied in StOut (a
  // write is taken in StIdle and applied in the next cycle, StIdle or StCalibGo), so p_hs's status
  // absorption there needs no clamp or clear term.
  state_e                             state_busy_d;
  logic [wf_formats_pkg::SelectW-1:0] status_busy_d;
  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_state
    state_e state_d_c;
    logic [wf_formats_pkg::SelectW-1:0] status_d_c;
    state_d_c  = state_q;
    status_d_c = status_q;
    case (state_q)
      StInit:     state_d_c = StIdle;
      StIdle:     state_d_c = StIdle;   // p_hs: the input handshake
      StCalibGo:  state_d_c = StCalib;
      StCalib:    if (calib_done) state_d_c = StAhrs;
      StAhrs:     if (ahrs_done) state_d_c = StHead;
      StHead:     if (head_done) state_d_c = StFlow;
      StFlow:     if (flow_done) state_d_c = StFusion;
      StFusion: begin
        if (fus_done) begin
          state_d_c = StOut;
        end
      end
      StOut:      state_d_c = StOut;    // p_hs: the output handshake
      default:    state_d_c = StIdle;
    endcase
    // Flags of calib .. flow_accum, final once the fusion runs (flow_accum's last step, where the fusion
    // starts, may still set its flag): absorbed at the fusion's last step, shown from StOut.
    if (state_q == StFusion && fus_done) begin
      status_d_c[wf_formats_pkg::StickySatCalib]    = status_q[wf_formats_pkg::StickySatCalib] | calib_sat;
      status_d_c[wf_formats_pkg::StickySatAhrs]     = status_q[wf_formats_pkg::StickySatAhrs] | ahrs_sat;
      status_d_c[wf_formats_pkg::StickySatFlow]     = status_q[wf_formats_pkg::StickySatFlow] | flow_sat;
      status_d_c[wf_formats_pkg::StickyGyroRestart] = status_q[wf_formats_pkg::StickyGyroRestart] | ahrs_restart;
      status_d_c[wf_formats_pkg::StickyZeroNorm]    = status_q[wf_formats_pkg::StickyZeroNorm] | ahrs_zero;
    end
    if (reg_clamp) begin
      status_d_c[wf_formats_pkg::StickyRegClamp] = 1'b1;
    end
    if (status_clear) begin
      status_d_c = '0;
    end
    state_busy_d  = state_d_c;
    status_busy_d = status_d_c;
  end

  // The handshakes. The fusion's flags are registered at its last step: shown in StOut (status_out),
  // absorbed when the output is taken.
  always_comb begin : p_hs
    state_e state_d_c;
    logic [wf_formats_pkg::SelectW-1:0] status_d_c;
    state_d_c  = state_busy_d;
    status_d_c = status_busy_d;
    if (accept) begin
      state_d_c = StCalibGo;
    end
    if (state_q == StOut && out_ready_i) begin
      state_d_c  = StIdle;
      status_d_c = status_out;
    end
    state_d  = state_d_c;
    status_d = status_d_c;
  end

  wf_dff #(.W(StateW + wf_formats_pkg::SelectW), .RstVal({StInit, wf_formats_pkg::SelectW'(0)})) u_state (
    .clk_i, .rst_ni,
    .d_i ({state_d, status_d}),
    .q_o ({state_q, status_q})
  );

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
