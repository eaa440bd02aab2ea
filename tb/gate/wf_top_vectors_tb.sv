// wf_top_vectors_tb: replays a chip trace (vectors written by scripts/syn/trace_vectors.py) on wf_top,
// RTL or mapped netlist alike, with the lock-step harness's protocol (tb/cosim/rtl_chip.cpp): reset, the
// register writes, then per record drive the inputs, handshake, wait for out_valid_o and compare every
// output field with the model's expected value. Prints "mismatches N", "cycles C" and "cycles_per_sample S"
// (the most cycles from the input handshake to the output, counted as the lock-step harness does).
//   +vectors=FILE   the vector file     +max=N   stop after N records (0: all)
//   +vcd=FILE       dump every net of the DUT from record +vcd_from=K (default 0) on, for switching activity
`timescale 1ns/10ps
module wf_top_vectors_tb;
  localparam int NumIn  = 28;   // input fields in model/formats/fields.def order
  localparam int NumOut = 15;   // output fields in model/formats/fields.def order
  localparam int Half   = 500;  // half clock period (ns): zero-delay simulation, the value is arbitrary
  localparam int MaxWait = 1 << 20;

  logic clk_i = 1'b0, rst_ni = 1'b1;
  logic reg_req_i = 1'b0, reg_we_i = 1'b0;
  logic [7:0] reg_addr_i = '0;
  logic signed [31:0] reg_wdata_i = '0;
  logic reg_ready_o, reg_err_o;
  logic [31:0] reg_rdata_o;
  logic in_valid_i = 1'b0, in_ready_o, out_valid_o, out_ready_i = 1'b1;
  logic [NumIn-1:0][63:0] in_v;   // packed: Icarus loops at time 0 on ports assigned from an unpacked array
  logic signed [63:0] exp_v [NumOut];
  int out_w [NumOut];

  logic [wf_formats_pkg::FieldAccelXW-1:0] accel_x_i;
  logic [wf_formats_pkg::FieldAccelYW-1:0] accel_y_i;
  logic [wf_formats_pkg::FieldAccelZW-1:0] accel_z_i;
  logic [wf_formats_pkg::FieldGyroXW-1:0] gyro_x_i;
  logic [wf_formats_pkg::FieldGyroYW-1:0] gyro_y_i;
  logic [wf_formats_pkg::FieldGyroZW-1:0] gyro_z_i;
  logic [wf_formats_pkg::FieldMagXW-1:0] mag_x_i;
  logic [wf_formats_pkg::FieldMagYW-1:0] mag_y_i;
  logic [wf_formats_pkg::FieldMagZW-1:0] mag_z_i;
  logic [wf_formats_pkg::FieldCam0DxW-1:0] cam0_dx_i;
  logic [wf_formats_pkg::FieldCam0DyW-1:0] cam0_dy_i;
  logic [wf_formats_pkg::FieldCam0SqualW-1:0] cam0_squal_i;
  logic [wf_formats_pkg::FieldCam1DxW-1:0] cam1_dx_i;
  logic [wf_formats_pkg::FieldCam1DyW-1:0] cam1_dy_i;
  logic [wf_formats_pkg::FieldCam1SqualW-1:0] cam1_squal_i;
  logic [wf_formats_pkg::FieldCam2DxW-1:0] cam2_dx_i;
  logic [wf_formats_pkg::FieldCam2DyW-1:0] cam2_dy_i;
  logic [wf_formats_pkg::FieldCam2SqualW-1:0] cam2_squal_i;
  logic [wf_formats_pkg::FieldCam3DxW-1:0] cam3_dx_i;
  logic [wf_formats_pkg::FieldCam3DyW-1:0] cam3_dy_i;
  logic [wf_formats_pkg::FieldCam3SqualW-1:0] cam3_squal_i;
  logic [wf_formats_pkg::FieldFixValidW-1:0] fix_valid_i;
  logic [wf_formats_pkg::FieldFixPxW-1:0] fix_px_i;
  logic [wf_formats_pkg::FieldFixPyW-1:0] fix_py_i;
  logic [wf_formats_pkg::FieldFixPzW-1:0] fix_pz_i;
  logic [wf_formats_pkg::FieldFixMxW-1:0] fix_mx_i;
  logic [wf_formats_pkg::FieldFixMyW-1:0] fix_my_i;
  logic [wf_formats_pkg::FieldFixMzW-1:0] fix_mz_i;
  logic [wf_formats_pkg::FieldQWW-1:0] q_w_o;
  logic [wf_formats_pkg::FieldQXW-1:0] q_x_o;
  logic [wf_formats_pkg::FieldQYW-1:0] q_y_o;
  logic [wf_formats_pkg::FieldQZW-1:0] q_z_o;
  logic [wf_formats_pkg::FieldHXW-1:0] h_x_o;
  logic [wf_formats_pkg::FieldHYW-1:0] h_y_o;
  logic [wf_formats_pkg::FieldHZW-1:0] h_z_o;
  logic [wf_formats_pkg::FieldDMxW-1:0] d_mx_o;
  logic [wf_formats_pkg::FieldDistW-1:0] dist_o;
  logic [wf_formats_pkg::FieldPXW-1:0] p_x_o;
  logic [wf_formats_pkg::FieldPYW-1:0] p_y_o;
  logic [wf_formats_pkg::FieldPZW-1:0] p_z_o;
  logic [wf_formats_pkg::FieldAlphaW-1:0] alpha_o;
  logic [wf_formats_pkg::FieldStatusW-1:0] status_o;
  logic [wf_formats_pkg::FieldFlagsW-1:0] flags_o;

  assign accel_x_i = in_v[0][wf_formats_pkg::FieldAccelXW-1:0];
  assign accel_y_i = in_v[1][wf_formats_pkg::FieldAccelYW-1:0];
  assign accel_z_i = in_v[2][wf_formats_pkg::FieldAccelZW-1:0];
  assign gyro_x_i = in_v[3][wf_formats_pkg::FieldGyroXW-1:0];
  assign gyro_y_i = in_v[4][wf_formats_pkg::FieldGyroYW-1:0];
  assign gyro_z_i = in_v[5][wf_formats_pkg::FieldGyroZW-1:0];
  assign mag_x_i = in_v[6][wf_formats_pkg::FieldMagXW-1:0];
  assign mag_y_i = in_v[7][wf_formats_pkg::FieldMagYW-1:0];
  assign mag_z_i = in_v[8][wf_formats_pkg::FieldMagZW-1:0];
  assign cam0_dx_i = in_v[9][wf_formats_pkg::FieldCam0DxW-1:0];
  assign cam0_dy_i = in_v[10][wf_formats_pkg::FieldCam0DyW-1:0];
  assign cam0_squal_i = in_v[11][wf_formats_pkg::FieldCam0SqualW-1:0];
  assign cam1_dx_i = in_v[12][wf_formats_pkg::FieldCam1DxW-1:0];
  assign cam1_dy_i = in_v[13][wf_formats_pkg::FieldCam1DyW-1:0];
  assign cam1_squal_i = in_v[14][wf_formats_pkg::FieldCam1SqualW-1:0];
  assign cam2_dx_i = in_v[15][wf_formats_pkg::FieldCam2DxW-1:0];
  assign cam2_dy_i = in_v[16][wf_formats_pkg::FieldCam2DyW-1:0];
  assign cam2_squal_i = in_v[17][wf_formats_pkg::FieldCam2SqualW-1:0];
  assign cam3_dx_i = in_v[18][wf_formats_pkg::FieldCam3DxW-1:0];
  assign cam3_dy_i = in_v[19][wf_formats_pkg::FieldCam3DyW-1:0];
  assign cam3_squal_i = in_v[20][wf_formats_pkg::FieldCam3SqualW-1:0];
  assign fix_valid_i = in_v[21][wf_formats_pkg::FieldFixValidW-1:0];
  assign fix_px_i = in_v[22][wf_formats_pkg::FieldFixPxW-1:0];
  assign fix_py_i = in_v[23][wf_formats_pkg::FieldFixPyW-1:0];
  assign fix_pz_i = in_v[24][wf_formats_pkg::FieldFixPzW-1:0];
  assign fix_mx_i = in_v[25][wf_formats_pkg::FieldFixMxW-1:0];
  assign fix_my_i = in_v[26][wf_formats_pkg::FieldFixMyW-1:0];
  assign fix_mz_i = in_v[27][wf_formats_pkg::FieldFixMzW-1:0];
  // The output port of field k, zero-extended (a function, not an always_comb over an array: Icarus
  // re-triggers an always_comb on the array it writes).
  function automatic logic [63:0] got(int k);
    case (k)
      0: got = 64'(q_w_o);
      1: got = 64'(q_x_o);
      2: got = 64'(q_y_o);
      3: got = 64'(q_z_o);
      4: got = 64'(h_x_o);
      5: got = 64'(h_y_o);
      6: got = 64'(h_z_o);
      7: got = 64'(d_mx_o);
      8: got = 64'(dist_o);
      9: got = 64'(p_x_o);
      10: got = 64'(p_y_o);
      11: got = 64'(p_z_o);
      12: got = 64'(alpha_o);
      13: got = 64'(status_o);
      14: got = 64'(flags_o);
      default: got = 'x;
    endcase
  endfunction
  initial begin
    out_w[0] = wf_formats_pkg::FieldQWW;
    out_w[1] = wf_formats_pkg::FieldQXW;
    out_w[2] = wf_formats_pkg::FieldQYW;
    out_w[3] = wf_formats_pkg::FieldQZW;
    out_w[4] = wf_formats_pkg::FieldHXW;
    out_w[5] = wf_formats_pkg::FieldHYW;
    out_w[6] = wf_formats_pkg::FieldHZW;
    out_w[7] = wf_formats_pkg::FieldDMxW;
    out_w[8] = wf_formats_pkg::FieldDistW;
    out_w[9] = wf_formats_pkg::FieldPXW;
    out_w[10] = wf_formats_pkg::FieldPYW;
    out_w[11] = wf_formats_pkg::FieldPZW;
    out_w[12] = wf_formats_pkg::FieldAlphaW;
    out_w[13] = wf_formats_pkg::FieldStatusW;
    out_w[14] = wf_formats_pkg::FieldFlagsW;
  end
  wf_top dut (.*);

  longint cycles = 0;
  task automatic tick;
    #Half clk_i = 1'b1;
    #Half clk_i = 1'b0;
    cycles++;
  endtask

  // The mismatch check: the low out_w bits of the port against the expected value (two's complement).
  function automatic bit differs(int k);
    logic [63:0] mask = (64'd1 << out_w[k]) - 64'd1;
    return ((got(k) ^ 64'(exp_v[k])) & mask) != 64'd0 || $isunknown(got(k) & mask);
  endfunction

  int sample_cycles = 0, rc, fd, nregs, nrec, maxrec, addr, mismatches = 0, done = 0;
  logic signed [63:0] data;
  string path, vcd;
  int vcd_from;
  initial begin
    for (int i = 0; i < NumIn; i++) in_v[i] = 0;
    if (!$value$plusargs("vectors=%s", path)) $fatal(1, "wf_top_vectors_tb: +vectors=FILE missing");
    if (!$value$plusargs("max=%d", maxrec)) maxrec = 0;
    if (!$value$plusargs("vcd_from=%d", vcd_from)) vcd_from = 0;
    if (!$value$plusargs("vcd=%s", vcd)) vcd = "";
    fd = $fopen(path, "r");
    if (fd == 0) $fatal(1, "wf_top_vectors_tb: cannot open %s", path);
    tick;           // reset released first: a 1 -> 0 edge at time 0 is not an edge to every simulator
    rst_ni = 1'b0;
    tick;
    tick;
    rst_ni = 1'b1;
    tick;
    rc = $fscanf(fd, "%d", nregs);
    for (int r = 0; r < nregs; r++) begin
      rc = $fscanf(fd, "%d %d", addr, data);
      reg_req_i = 1'b1;
      reg_we_i = 1'b1;
      reg_addr_i = 8'(addr);
      reg_wdata_i = 32'(data);
      tick;
      reg_req_i = 1'b0;
      reg_we_i = 1'b0;
    end
    rc = $fscanf(fd, "%d", nrec);
    if (maxrec != 0 && maxrec < nrec) nrec = maxrec;
    for (int s = 0; s < nrec; s++) begin
      if (vcd != "" && s == vcd_from) begin
        $dumpfile(vcd);
        $dumpvars(1, dut);  // the netlist's nets, not the cell models' insides
      end
      for (int i = 0; i < NumIn; i++) begin
        rc = $fscanf(fd, "%d", data);
        in_v[i] = data;
      end
      for (int i = 0; i < NumOut; i++) rc = $fscanf(fd, "%d", exp_v[i]);
      in_valid_i = 1'b1;
      #1;
      for (int w = 0; !in_ready_o; w++) begin
        if (w > MaxWait) $fatal(1, "wf_top_vectors_tb: input never accepted at record %0d", s);
        tick;
      end
      tick;
      in_valid_i = 1'b0;
      #1;
      for (int w = 0; !out_valid_o; w++) begin
        if (w > MaxWait) $fatal(1, "wf_top_vectors_tb: no output at record %0d", s);
        tick;
        if (w + 2 > sample_cycles) sample_cycles = w + 2;  // counted as tb/cosim/rtl_chip.cpp does
      end
      for (int k = 0; k < NumOut; k++) begin
        if (differs(k)) begin
          if (mismatches < 10) $display("mismatch record %0d field %0d: expected %0d got %h", s, k, exp_v[k], got(k));
          mismatches++;
        end
      end
      tick;
      done++;
    end
    $display("records %0d", done);
    $display("mismatches %0d", mismatches);
    $display("cycles %0d", cycles);
    $display("cycles_per_sample %0d", sample_cycles);
    $finish;
  end
endmodule
