// wf_flow_accum: optical-flow accumulation (eq 3.5). Operation sequence of
// model/datapath/flow_accum.cpp (docs/model.md, "flow_accum"):
//   contact c  = CamMask[c] & (squal_c >= SqualMin);  sum = sum of contact dx (CountSum, exact);  n = #contact
//   n > 0:  mean = CountMean(sum * Recip(1/n));  D_mx = Dmx(mean * DxCoef)   (else D_mx = 0, no cast)
//   dist   = Dist(dist + |D_mx|)                       (the sum aligned to Dmx's finer LSB, then one cast)
// Iterative: step 0 and 1 use the shared multiplier, step 2 the distance adder; 3 cycles.
module wf_flow_accum #(
  parameter int NumCams   = 4,
  parameter int CountW    = wf_formats_pkg::CamCountW,
  parameter int SqualW    = wf_formats_pkg::SqualW,
  parameter int SumW      = wf_formats_pkg::CountSumW,
  parameter int CoefW     = wf_formats_pkg::DxCoefW,
  parameter int CoefF     = wf_formats_pkg::DxCoefF,
  parameter int RecipW    = wf_formats_pkg::RecipW,
  parameter int RecipF    = wf_formats_pkg::RecipF,
  parameter int MeanW     = wf_formats_pkg::CountMeanW,
  parameter int MeanF     = wf_formats_pkg::CountMeanF,
  parameter int MeanQuant = wf_formats_pkg::CountMeanQuant,
  parameter int MeanOvf   = wf_formats_pkg::CountMeanOvf,
  parameter int DmxW      = wf_formats_pkg::DmxW,
  parameter int DmxF      = wf_formats_pkg::DmxF,
  parameter int DmxQuant  = wf_formats_pkg::DmxQuant,
  parameter int DmxOvf    = wf_formats_pkg::DmxOvf,
  parameter int DistW     = wf_formats_pkg::DistW,
  parameter int DistF     = wf_formats_pkg::DistF,
  parameter int DistQuant = wf_formats_pkg::DistQuant,
  parameter int DistOvf   = wf_formats_pkg::DistOvf,
  parameter int MulW      = wf_formats_pkg::MulW
) (
  input  logic                              clk_i,
  input  logic                              rst_ni,
  input  logic                              init_i,     // state reset: total distance to zero
  input  logic                              start_i,    // inputs held until done_o
  input  logic [NumCams*CountW-1:0]         dx_i,        // CamCount raw, camera c at [CountW*c +: CountW]
  input  logic [NumCams*SqualW-1:0]         squal_i,     // Squal raw
  input  logic        [SqualW-1:0]          squal_min_i,
  input  logic        [NumCams-1:0]         cam_mask_i,
  input  logic signed [CoefW-1:0]           dx_coef_i,   // DxCoef raw
  output logic signed [DmxW-1:0]            d_mx_o,      // valid the cycle after done_o
  output logic signed [DistW-1:0]           dist_o,
  output logic                              sat_o,       // a cast clipped during the last pass
  output logic                              done_o,
  output logic signed [MulW-1:0]            mul_a_o,
  output logic signed [MulW-1:0]            mul_b_o,
  input  logic signed [2*MulW-1:0]          mul_p_i
);
  localparam int Steps = 3;
  localparam int NW    = $clog2(NumCams + 1);
  localparam int MagW  = DmxW + 1;                  // |D_mx| of the most negative code
  localparam int Align = DmxF - DistF;              // Dmx has the finer LSB (model static_assert)
  localparam int SumDW = DistW + Align + 2;         // aligned distance plus |D_mx|, one carry

  // 1/n in Recip for a constant n >= 1: round(2^RecipF / n) (model kRecip). Only ever called with
  // loop constants, so it folds to a table; no divider is built.
  function automatic logic signed [RecipW-1:0] recip_const(input int n);
    logic [63:0] num, den;
    num = 64'd1 << RecipF;
    den = 64'(n);
    recip_const = RecipW'((num + (den >> 1)) / den);
  endfunction

  // Contact and the exact count sum (combinational on the held inputs), {n_contact, sum}. A function,
  // not an always_comb that accumulates into its own outputs: no intermediate value reaches another
  // process (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  function automatic logic [NW+SumW-1:0] contact_sum(input logic [NumCams*CountW-1:0] dx,
                                                     input logic [NumCams*SqualW-1:0] squal,
                                                     input logic [SqualW-1:0]         squal_min,
                                                     input logic [NumCams-1:0]        mask);
    logic signed [SumW-1:0] acc;
    logic        [NW-1:0]   cnt;
    acc = '0;
    cnt = '0;
    for (int c = 0; c < NumCams; c++) begin
      if (mask[c] && (squal[SqualW*c +: SqualW] >= squal_min)) begin
        acc = acc + SumW'($signed(dx[CountW*c +: CountW]));
        cnt = cnt + NW'(1);
      end
    end
    contact_sum = {cnt, acc};
  endfunction

  logic signed [SumW-1:0] sum;
  logic        [NW-1:0]   n_contact;
  assign {n_contact, sum} = contact_sum(dx_i, squal_i, squal_min_i, cam_mask_i);

  logic [1:0] step;
  logic       busy;
  logic       last;
  wf_seq #(.Steps(Steps)) u_seq (
    .clk_i, .rst_ni, .start_i,
    .busy_o (busy),
    .step_o (step),
    .done_o (last)
  );

  logic signed [MeanW-1:0] mean_q, mean_d;
  logic signed [DmxW-1:0]  d_mx_q, d_mx_d;
  logic signed [DistW-1:0] dist_q, dist_d;
  logic                    sat_q, sat_d;

  assign mul_a_o = (step == 2'd0) ? MulW'(sum) : MulW'(mean_q);
  logic signed [RecipW-1:0] recip;
  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_recip
    logic signed [RecipW-1:0] recip_c;
    recip_c = '0;
    for (int k = 1; k <= NumCams; k++) begin
      if (n_contact == NW'(k)) begin
        recip_c = recip_const(k);
      end
    end
    recip = recip_c;
  end

  assign mul_b_o = (step == 2'd0) ? MulW'(recip) : MulW'(dx_coef_i);

  // Step 0: the mean in CountMean (from F(RecipF)); step 1: metres in Dmx (from F(MeanF + CoefF)).
  logic signed [MeanW-1:0] p0_cast;
  logic signed [DmxW-1:0]  p1_cast;
  logic                    p0_ovf, p1_ovf;
  wf_fx_resize #(
    .InW(2 * MulW), .InF(RecipF), .OutW(MeanW), .OutF(MeanF), .Quant(MeanQuant), .Ovf(MeanOvf)
  ) u_cast_mean (
    .in_i (mul_p_i), .out_o (p0_cast), .ovf_o (p0_ovf)
  );
  wf_fx_resize #(
    .InW(2 * MulW), .InF(MeanF + CoefF), .OutW(DmxW), .OutF(DmxF), .Quant(DmxQuant), .Ovf(DmxOvf)
  ) u_cast_dmx (
    .in_i (mul_p_i), .out_o (p1_cast), .ovf_o (p1_ovf)
  );

  // dist + |D_mx| in F(DmxF), cast to Dist.
  logic signed [MagW-1:0]  mag;
  logic signed [SumDW-1:0] dist_sum;
  logic signed [DistW-1:0] dist_cast;
  logic                    dist_ovf;
  assign mag      = d_mx_q[DmxW-1] ? -(MagW'(d_mx_q)) : MagW'(d_mx_q);
  assign dist_sum = (SumDW'(dist_q) <<< Align) + SumDW'(mag);
  wf_fx_resize #(
    .InW(SumDW), .InF(DmxF), .OutW(DistW), .OutF(DistF), .Quant(DistQuant), .Ovf(DistOvf)
  ) u_cast_dist (
    .in_i (dist_sum), .out_o (dist_cast), .ovf_o (dist_ovf)
  );

  logic have_contact;
  assign have_contact = (n_contact != '0);

  // Block-local results, each output assigned once: no intermediate value reaches another process
  // (Icarus 11 loops on those: docs/chip-pins.md, "Icarus").
  always_comb begin : p_next
    logic signed [MeanW-1:0] mean_d_c;
    logic signed [DmxW-1:0] d_mx_d_c;
    logic signed [DistW-1:0] dist_d_c;
    logic sat_d_c;
    mean_d_c   = mean_q;
    d_mx_d_c   = d_mx_q;
    dist_d_c   = dist_q;
    sat_d_c    = sat_q;
    if (start_i && !busy) begin
      sat_d_c = 1'b0;
    end
    if (busy) begin
      case (step)
        2'd0: begin
          mean_d_c   = p0_cast;
          sat_d_c    = sat_q | (p0_ovf & have_contact);
        end
        2'd1: begin
          d_mx_d_c = have_contact ? p1_cast : '0;
          sat_d_c  = sat_q | (p1_ovf & have_contact);
        end
        2'd2: begin
          dist_d_c = dist_cast;
          sat_d_c  = sat_q | dist_ovf;
        end
        default: begin
          dist_d_c = dist_q;
        end
      endcase
    end
    if (init_i) begin
      dist_d_c = '0;
    end
    mean_d = mean_d_c;
    d_mx_d = d_mx_d_c;
    dist_d = dist_d_c;
    sat_d  = sat_d_c;
  end

  wf_dff #(.W(1)) u_state (
    .clk_i, .rst_ni,
    .d_i (sat_d),
    .q_o (sat_q)
  );
  // The mean and D_mx are written in every run before they are read; the distance is set by init_i,
  // which wf_top raises in the first cycle after every reset (docs/rtl.md, "Flops without reset").
  // The 32-bit fields first (lowest bits), so they stay word-aligned in a simulator's copy of the vector
  // (docs/rtl.md, "Co-simulation speed").
  wf_dff_nr #(.W(MeanW + DmxW + DistW)) u_data (
    .clk_i,
    .d_i ({dist_d, mean_d, d_mx_d}),
    .q_o ({dist_q, mean_q, d_mx_q})
  );

  assign d_mx_o = d_mx_q;
  assign dist_o = dist_q;
  assign sat_o  = sat_q;
  assign done_o = last;
endmodule
